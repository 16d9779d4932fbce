// `--threads auto` is the default of mdem run: the usable cores (OMP_NUM_THREADS when set), the
// governor may use fewer while running, and run.h5 keeps the counts used (/meta thread_history).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "h5/file.hpp"
#include "scratch_dir.hpp"

using namespace mdem;

namespace {

using Ran = test::CliRun;
Ran run(const test::ScratchDir& dir, const std::string& env, const std::string& args) {
  const std::string scenario = std::string(MDEM_SOURCE_DIR) + "/scenarios/bench/specimen.yaml";
  return test::run_cli(dir, "run " + scenario + " --duration 0.0002 -q -o " + (dir / "run.h5").string() + " " + args, env);
}

}  // namespace

TEST(ThreadsCli, AutoTakesOmpNumThreadsAndKeepsTheCountsInTheRunFile) {
  test::ScratchDir dir;
  const Ran r = run(dir, "OMP_NUM_THREADS=2", "");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("on 2 thread(s) (auto: OMP_NUM_THREADS=2; adapted while running)"), std::string::npos) << r.out;
  h5::File f((dir / "run.h5").string(), h5::File::Mode::read);
  EXPECT_EQ(f.attr_int("/meta", "threads").value_or(0), 2);
  const std::string history = f.attr_string("/meta", "thread_history").value_or("");
  EXPECT_EQ(history.rfind("2 threads from step 0", 0), 0u) << history;
}

TEST(ThreadsCli, OneUsableCoreRunsOnOneThreadWithoutAGovernor) {
  test::ScratchDir dir;
  const Ran r = run(dir, "OMP_NUM_THREADS=1", "--threads auto");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("on 1 thread(s) (auto: OMP_NUM_THREADS=1)"), std::string::npos) << r.out;
  h5::File f((dir / "run.h5").string(), h5::File::Mode::read);
  EXPECT_EQ(f.attr_string("/meta", "thread_history").value_or(""), "1 thread throughout");
}

TEST(ThreadsCli, AGivenCountIsKeptWhateverOmpNumThreadsSays) {
  test::ScratchDir dir;
  const Ran r = run(dir, "OMP_NUM_THREADS=2", "--threads 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("on 1 thread(s)\n"), std::string::npos) << r.out;
}

// A given count above 1 is the most the run uses: the governor may step down while fewer
// threads step faster (a core taken by another process), as under auto.
TEST(ThreadsCli, AGivenCountIsTheMostTheRunUsesAndAdapts) {
  test::ScratchDir dir;
  const Ran r = run(dir, "OMP_NUM_THREADS=1", "--threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("on 2 thread(s) (at most 2; adapted while running)\n"), std::string::npos) << r.out;
  h5::File f((dir / "run.h5").string(), h5::File::Mode::read);
  EXPECT_EQ(f.attr_int("/meta", "threads").value_or(0), 2);
  const std::string history = f.attr_string("/meta", "thread_history").value_or("");
  EXPECT_EQ(history.rfind("2 threads from step 0", 0), 0u) << history;
}

TEST(ThreadsCli, FixedThreadsKeepsTheCountThroughout) {
  test::ScratchDir dir;
  const Ran r = run(dir, "OMP_NUM_THREADS=1", "--threads 2 --fixed-threads");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("on 2 thread(s)\n"), std::string::npos) << r.out;
  h5::File f((dir / "run.h5").string(), h5::File::Mode::read);
  EXPECT_EQ(f.attr_string("/meta", "thread_history").value_or(""), "2 threads throughout");
}

TEST(ThreadsCli, ABadCountIsOneLineAndStatus2) {
  test::ScratchDir dir;
  for (const char* bad : {"0", "two", "2x", "1025"}) {
    const Ran r = run(dir, "", std::string("--threads ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err, std::string("--threads: expected auto or a whole number from 1 to 1024, got \"") + bad + "\"\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "run.h5")) << bad;
  }
}
