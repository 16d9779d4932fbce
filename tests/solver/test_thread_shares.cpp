// The threads' shares of the discs follow their measured speeds (solver/thread_shares.hpp).
#include <gtest/gtest.h>

#include "solver/thread_shares.hpp"

using mdem::solver::ThreadShares;

namespace {

// Feeds 16 steps in which each thread takes `seconds_per_disc[t]` per disc of its share.
void run_steps(ThreadShares& s, const std::vector<double>& seconds_per_disc) {
  const int team = static_cast<int>(seconds_per_disc.size());
  for (int step = 0; step < 16; ++step) {
    for (int t = 0; t < team; ++t) {
      const auto [begin, end] = s.share(t, team);
      s.add_busy(t, team, seconds_per_disc[static_cast<std::size_t>(t)] * static_cast<double>(end - begin));
    }
    s.after_step();
  }
}

}  // namespace

TEST(ThreadShares, StartEvenAndCoverEveryDiscOnce) {
  ThreadShares s;
  s.reset(10, 3);
  EXPECT_EQ(s.share(0, 3), std::make_pair(int64_t{0}, int64_t{3}));
  EXPECT_EQ(s.share(1, 3), std::make_pair(int64_t{3}, int64_t{6}));
  EXPECT_EQ(s.share(2, 3), std::make_pair(int64_t{6}, int64_t{10}));
  // A team of another size (OpenMP gave fewer threads) still covers all discs.
  EXPECT_EQ(s.share(0, 2), std::make_pair(int64_t{0}, int64_t{5}));
  EXPECT_EQ(s.share(1, 2), std::make_pair(int64_t{5}, int64_t{10}));
}

TEST(ThreadShares, SlowerThreadGetsFewerDiscs) {
  // Thread 0 twice as slow per disc: balanced shares are 1/3 and 2/3. Each rebalance moves
  // halfway, so after k rebalances the bound is 1/3 + (1/2 − 1/3)/2^k of the way.
  ThreadShares s;
  const int64_t n = 300000;
  s.reset(n, 2);
  for (int k = 1; k <= 6; ++k) {
    run_steps(s, {2e-9, 1e-9});
    const double expected = n / 3.0 + (n / 2.0 - n / 3.0) / static_cast<double>(1 << k);
    EXPECT_NEAR(static_cast<double>(s.share(0, 2).second), expected, 0.01 * n) << "after " << k << " rebalances";
  }
  EXPECT_EQ(s.share(0, 2).second, s.share(1, 2).first);
  EXPECT_EQ(s.share(1, 2).second, n);
}

TEST(ThreadShares, EqualThreadsKeepTheirShares) {
  ThreadShares s;
  s.reset(1000, 2);
  run_steps(s, {1e-9, 1.02e-9});  // within 3%: not worth moving data between caches
  EXPECT_EQ(s.share(0, 2).second, 500);
}
