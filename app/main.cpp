// mdem command line: run, calibrate, report, demo.
#include <CLI/CLI.hpp>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"mdem — Modified Distinct Element Method for concrete structures under earthquakes"};
  app.set_version_flag("--version", std::string("mdem ") + MDEM_VERSION);
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
