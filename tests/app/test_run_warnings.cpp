// What a run warned of at its start (here: a material calibrated at another particle size and on
// another packing, run with --allow-uncalibrated) travels with its results: `mdem run` keeps it
// in /meta/warnings of run.h5, and `mdem report` lists it under Notes, so a report never says
// "none" over a caveat.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "reports/run_file.hpp"
#include "scratch_dir.hpp"

using namespace mdem;

namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The lines of `text` that start with "warning: ", without that prefix.
std::vector<std::string> warnings_in(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("warning: ", 0) == 0) out.push_back(line.substr(9));
  return out;
}

}  // namespace

TEST(RunWarnings, KeptInTheRunFileAndShownInTheReport) {
  test::ScratchDir dir;
  // Fig. 10 with the concrete calibrated on a random 5–10 mm packing, on the pier's 50 mm lattice.
  const std::string src = std::string(MDEM_SOURCE_DIR);
  std::string text = read_text(src + "/scenarios/paper/fig10-rc-short-rebars-sine.yaml");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"../../materials/c30-triangular.material.yaml",
                                                                     src + "/materials/c30.material.yaml"}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const std::string scenario = (dir / "fig10-random-c30.yaml").string();
  std::ofstream(scenario) << text;
  const std::string run = (dir / "run.h5").string();
  const std::string cmd = std::string(MDEM_BINARY) + " run " + scenario +
                          " --allow-uncalibrated --duration 0.001 --threads 1 -o " + run + " > " +
                          (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "err.txt");
  const std::vector<std::string> said = warnings_in(read_text(dir / "err.txt"));
  // The concrete: another packing and another particle size (the bars are the concrete's).
  ASSERT_GE(said.size(), 2u) << read_text(dir / "err.txt");
  bool packing = false;
  for (const auto& w : said)
    packing = packing || w.rfind("materials.concrete: calibrated on a random packing, used on a triangular one", 0) == 0;
  EXPECT_TRUE(packing) << read_text(dir / "err.txt");

  const reports::RunFile file(run);
  EXPECT_EQ(file.meta().warnings, said);  // every one, word for word, in the order said

  const std::string report = std::string(MDEM_BINARY) + " report " + run + " -o " + (dir / "report").string() +
                             " > /dev/null 2>&1";
  ASSERT_EQ(std::system(report.c_str()), 0);
  const std::string html = read_text(dir / "report" / "report.html");
  EXPECT_EQ(html.find("<p class=\"note\">none</p>"), std::string::npos) << "Notes says none";
  EXPECT_NE(html.find("The run warned: materials.concrete: calibrated at particle size"), std::string::npos);
  EXPECT_NE(html.find("The run warned: materials.concrete: calibrated on a random packing"), std::string::npos);
}
