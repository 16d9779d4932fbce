// A run that is not on a terminal (nohup, a batch scheduler) prints a full progress line every
// --progress-every, and every run keeps NAME.log beside run.h5: the command, the version,
// what it printed, progress lines and the exit status (app/progress.hpp). A refused run keeps none.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "scratch_dir.hpp"

using namespace mdem;

namespace {

int count_progress_lines(const std::string& text) {
  static const std::regex line(R"(step \d+/\d+ \(\d+\.\d%\), t = \S+/\S+ s, \S+ steps/s, ETA \d+:\d\d:\d\d, cracks \d+)");
  return static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), line), std::sregex_iterator()));
}

using test::read_text;

int run(const test::ScratchDir& dir, const std::string& args) {
  // Fig. 7's wall for 50 ms on one thread: 3.5 s of step loop on the 2-core machine, quiet (12 ms
  // took 0.9 s there in session 12, under the 1 s between progress lines, and the tests failed).
  const std::string scenario = std::string(MDEM_SOURCE_DIR) + "/scenarios/paper/fig7-wall-random-sine.yaml";
  return test::run_cli(dir, "run " + scenario + " --duration 0.05 --threads 1 -o " + (dir / "run.h5").string() + " " + args)
      .status;
}

}  // namespace

TEST(RunLog, BatchRunPrintsProgressLinesAndKeepsALog) {
  test::ScratchDir dir;
  ASSERT_EQ(run(dir, "--progress-every 1s"), 0) << read_text(dir / "err.txt");
  const std::string err = read_text(dir / "err.txt");
  EXPECT_GE(count_progress_lines(err), 1) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos) << "no terminal status line into a file";
  const std::string log = read_text(dir / "run.log");
  EXPECT_EQ(log.rfind("mdem " MDEM_VERSION ", started ", 0), 0u) << log;
  EXPECT_NE(log.find("command: " + std::string(MDEM_BINARY) + " run "), std::string::npos) << log;
  EXPECT_NE(log.find("warning: materials.wall: "), std::string::npos) << "the warnings, as printed";
  EXPECT_NE(log.find("mdem run: Masonry wall, random packing, sine (paper Fig. 7)"), std::string::npos);
  EXPECT_EQ(count_progress_lines(log), count_progress_lines(err));
  EXPECT_NE(log.find("finished after "), std::string::npos);
  EXPECT_NE(log.find("\nexit status 0 at "), std::string::npos) << log;
}

TEST(RunLog, QuietRunStillLogsItsProgress) {
  test::ScratchDir dir;
  ASSERT_EQ(run(dir, "-q --progress-every 1s"), 0) << read_text(dir / "err.txt");
  EXPECT_EQ(count_progress_lines(read_text(dir / "err.txt")), 0);
  EXPECT_GE(count_progress_lines(read_text(dir / "run.log")), 1) << read_text(dir / "run.log");
}

TEST(RunLog, ARefusedRunKeepsNoLog) {
  test::ScratchDir dir;
  EXPECT_EQ(run(dir, "--progress-every 0.1s"), 2);
  EXPECT_EQ(read_text(dir / "err.txt"),
            "--progress-every: expected a wall time of at least 1 s (30s, 2min, 1h) or off, got \"0.1s\"\n");
  EXPECT_EQ(run(dir, "--checkpoint-every 1"), 2);  // refused inside mdem run, after its log began
  EXPECT_FALSE(std::filesystem::exists(dir / "run.log"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run.h5"));
}
