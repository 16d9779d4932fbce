// The thread count of a run: the usable cores, and the governor that changes the count while
// the run goes on (solver/threads.hpp); a change of count at any step changes no result.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "solver/simulation.hpp"
#include "solver/threads.hpp"
#include "test_models.hpp"

namespace {

using mdem::solver::ThreadGovernor;
namespace fixtures = mdem::fixtures;

// Feeds the governor stretches of `dt` seconds at the rate `rate(threads)` until `seconds` have
// passed; returns the thread counts it ran at, one per stretch.
template <class Rate>
std::vector<int> drive(ThreadGovernor& g, Rate rate, double seconds, double dt = 0.25) {
  std::vector<int> used;
  int64_t step = 0;
  for (double t = 0.0; t < seconds; t += dt) {
    used.push_back(g.threads());
    const auto steps = static_cast<int64_t>(rate(g.threads()) * dt);
    step += steps;
    g.report(step, steps, dt);
  }
  return used;
}

int count_of(const std::vector<int>& used, int n) { return static_cast<int>(std::count(used.begin(), used.end(), n)); }

// One other CPU-bound process on a 2-core machine (issue 17: 11.2 M particle-steps/s on one
// thread, 1.13 M on two): the governor must leave 2 threads after its first window and stay on 1.
TEST(ThreadGovernor, StepsDownWhenOneThreadIsFasterAndStaysThere) {
  ThreadGovernor g(2, 2, 2.0, 20.0);
  const auto used = drive(g, [](int n) { return n == 1 ? 11.2e3 : 1.13e3; }, 300.0);
  // 2 s at 2 threads, then 1 thread; probes of 2 again lose (their windows are 2 s each,
  // after 20, 40, 80, 160 s of backoff): at most 5 windows on 2 threads in 300 s.
  EXPECT_EQ(g.changes().front().to, 1);
  EXPECT_EQ(g.changes().front().step, 8 * 282);  // after the first 2 s window: 8 stretches of 282 steps
  EXPECT_EQ(g.threads(), 1);
  EXPECT_LE(count_of(used, 2), 5 * 8);  // 8 stretches of 0.25 s per window
  EXPECT_GE(count_of(used, 1), static_cast<int>(used.size()) - 5 * 8);
}

// A quiet machine (2 threads 1.9× faster): the probes of 1 thread lose and come back less and less
// often (20, 40, 80, 160, 320 s): in 600 s at most 6 probe windows of 2 s.
TEST(ThreadGovernor, KeepsTwoThreadsOnAQuietMachineAndProbesLessOften) {
  ThreadGovernor g(2, 2, 2.0, 20.0);
  const auto used = drive(g, [](int n) { return n == 2 ? 19.0e3 : 10.0e3; }, 600.0);
  EXPECT_EQ(g.threads(), 2);
  const int probes = count_of(used, 1) / 8;
  EXPECT_GE(probes, 3);
  EXPECT_LE(probes, 6);
  for (std::size_t k = 0; k + 1 < g.changes().size(); k += 2) {  // each probe and its return
    EXPECT_EQ(g.changes()[k].to, 1);
    EXPECT_EQ(g.changes()[k + 1].to, 2);
  }
}

// The other process ends: after stepping down, a probe of one more thread wins and stays.
TEST(ThreadGovernor, StepsBackUpWhenTheOtherProcessEnds) {
  ThreadGovernor g(2, 2, 2.0, 20.0);
  bool loaded = true;
  auto rate = [&](int n) { return loaded ? (n == 1 ? 11.0e3 : 1.1e3) : (n == 2 ? 20.0e3 : 11.0e3); };
  drive(g, rate, 60.0);
  ASSERT_EQ(g.threads(), 1);
  loaded = false;
  drive(g, rate, 400.0);
  EXPECT_EQ(g.threads(), 2);
  EXPECT_NE(g.history().find("1 from step"), std::string::npos) << g.history();
}

TEST(ThreadGovernor, OneCoreNeverChanges) {
  ThreadGovernor g(1, 1);
  drive(g, [](int) { return 1e4; }, 100.0);
  EXPECT_TRUE(g.changes().empty());
  EXPECT_EQ(g.history(), "1 thread from step 0");
}

class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v, had_ = true;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_) setenv(name_.c_str(), old_.c_str(), 1);
    else unsetenv(name_.c_str());
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

TEST(UsableCores, OmpNumThreadsWins) {
  ScopedEnv env("OMP_NUM_THREADS", "3,1");
  const auto c = mdem::solver::usable_cores();
  EXPECT_EQ(c.count, 3);
  EXPECT_EQ(c.basis, "OMP_NUM_THREADS=3,1");
}

TEST(UsableCores, CgroupQuotaBoundsTheAffinityMask) {
  ScopedEnv env("OMP_NUM_THREADS", nullptr);
  const auto dir = std::filesystem::temp_directory_path() / ("mdem-cgroup-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const int affinity = mdem::solver::usable_cores(dir.string()).count;  // no quota files: the mask
  EXPECT_GE(affinity, 1);
  std::ofstream(dir / "cpu.max") << "50000 100000\n";  // half a CPU: rounded up to 1
  EXPECT_EQ(mdem::solver::usable_cores(dir.string()).count, 1);
  std::ofstream(dir / "cpu.max") << "max 100000\n";  // no quota
  EXPECT_EQ(mdem::solver::usable_cores(dir.string()).count, affinity);
  std::filesystem::remove_all(dir);
}

// The governor may change the count at any step: positions, velocities and the crack log of a
// block crushed while the count changes every few steps are bit-identical to one thread's.
TEST(ThreadGovernor, ChangingTheCountMidRunChangesNoResult) {
  mdem::solver::Simulation fixed(fixtures::compressed_block(1, 30.0, 9.81, 2e-3));
  mdem::solver::Simulation varied(fixtures::compressed_block(2, 30.0, 9.81, 2e-3));
  const int counts[] = {2, 1, 3, 2, 1};
  for (int k = 0; k < 3000; ++k) {
    if (k % 7 == 0) varied.set_threads(counts[(k / 7) % 5]);
    ASSERT_TRUE(fixed.step());
    ASSERT_TRUE(varied.step());
  }
  ASSERT_FALSE(fixed.cracks().empty()) << "the block must crack for the test to mean something";
  ASSERT_EQ(fixed.cracks().size(), varied.cracks().size());
  const auto& a = fixed.discs().kin;
  const auto& b = varied.discs().kin;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].x, b[k].x) << k;
    ASSERT_EQ(a[k].z, b[k].z) << k;
    ASSERT_EQ(a[k].vx, b[k].vx) << k;
  }
  for (std::size_t q = 0; q < fixed.cracks().size(); ++q) EXPECT_EQ(fixed.cracks()[q].bond, varied.cracks()[q].bond);
}

}  // namespace
