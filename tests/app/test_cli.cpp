// The command line's own words (issue 16): `mdem help [COMMAND]`, `mdem version`/`-V`, an
// unknown command named as such, each command's help with its own examples, and --duration
// with units as in the YAML.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "scratch_dir.hpp"

using namespace mdem;

namespace {

using Ran = test::CliRun;
Ran mdem_cli(const test::ScratchDir& dir, const std::string& args) { return test::run_cli(dir, args); }

}  // namespace

TEST(Cli, AnUnknownCommandIsNamed) {
  test::ScratchDir dir;
  const Ran r = mdem_cli(dir, "foo");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mdem: unknown command \"foo\"; the commands are run, calibrate, report, demo, sweep (mdem help COMMAND)\n");
}

TEST(Cli, HelpAndVersionAreCommandsToo) {
  test::ScratchDir dir;
  const Ran help = mdem_cli(dir, "help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("Subcommands:"), std::string::npos) << help.out;
  const Ran run_help = mdem_cli(dir, "help run");
  EXPECT_EQ(run_help.status, 0);
  EXPECT_NE(run_help.out.find("--resume"), std::string::npos) << run_help.out;
  for (const char* v : {"version", "-V", "--version"}) {
    const Ran r = mdem_cli(dir, v);
    EXPECT_EQ(r.status, 0) << v;
    EXPECT_EQ(r.out.rfind("mdem " MDEM_VERSION " (commit ", 0), 0u) << v << ": " << r.out;
    EXPECT_NE(r.out.find("physics version "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("built with HDF5 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("NLopt "), std::string::npos) << r.out;
  }
}

TEST(Cli, EachCommandsHelpHasItsOwnExamples) {
  test::ScratchDir dir;
  const std::string run = mdem_cli(dir, "run --help").out, report = mdem_cli(dir, "report --help").out,
                    calibrate = mdem_cli(dir, "calibrate --help").out, demo = mdem_cli(dir, "demo --help").out;
  EXPECT_NE(run.find("mdem run --resume pier.h5"), std::string::npos) << run;
  EXPECT_EQ(run.find("mdem demo -o"), std::string::npos) << run;
  EXPECT_NE(report.find("mdem report fig9.h5 fig10.h5"), std::string::npos) << report;
  EXPECT_EQ(report.find("mdem run "), std::string::npos) << report;
  EXPECT_NE(calibrate.find("mdem calibrate materials/c30.mix.yaml"), std::string::npos) << calibrate;
  EXPECT_NE(demo.find("mdem demo -o demo-output"), std::string::npos) << demo;
  EXPECT_EQ(demo.find("mdem calibrate "), std::string::npos) << demo;
}

TEST(Cli, DurationTakesUnitsAsTheYamlDoes) {
  test::ScratchDir dir;
  const std::string scenario = std::string(MDEM_SOURCE_DIR) + "/scenarios/bench/specimen.yaml";
  for (const char* d : {"0.2ms", "0.2 ms", "0.0002", "200us"}) {
    const Ran r = mdem_cli(dir, "run " + scenario + " -q --threads 1 --force -o " + (dir / "run.h5").string() +
                                    " --duration '" + d + "'");
    EXPECT_EQ(r.status, 0) << d << ": " << r.err;
    EXPECT_NE(r.out.find(" steps to 0.0002 s on 1 thread(s)"), std::string::npos) << d << ": " << r.out;
  }
  // The range is the scenario's `duration:` one (app/input_ranges.hpp): up to 10^6 s.
  for (const char* d : {"10kg", "2e6", "0", "nan"}) {
    const Ran bad = mdem_cli(dir, "run " + scenario + " -o " + (dir / "x.h5").string() + " --duration " + d);
    EXPECT_EQ(bad.status, 2) << d;
    EXPECT_NE(bad.err.find("--duration: expected a positive time up to 1e+06 s (seconds, or with a unit: 10 ms, 2 s, "
                           "1 min), got \"" + std::string(d) + "\""),
              std::string::npos)
        << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.h5")) << d;
  }
}
