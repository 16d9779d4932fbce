// Which discs each thread works on in the loops of a step. Each thread keeps one contiguous
// share for the whole step and from step to step (its data stays in its core's cache), and
// the shares follow the threads' measured speeds: a virtual core that runs slower (shared
// with another tenant, measured up to 45% on the 2-core VM, docs/performance.md) gets fewer
// discs. Results do not depend on the shares: every pair writes only its own result and every
// disc sums its pairs in a fixed order.
#pragma once
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace mdem::solver {

class ThreadShares {
 public:
  // Even shares of n discs for `threads` threads.
  void reset(int64_t n, int threads) {
    n_ = n;
    bounds_.resize(static_cast<std::size_t>(threads) + 1);
    for (int t = 0; t <= threads; ++t) bounds_[static_cast<std::size_t>(t)] = n * t / threads;
    busy_.assign(static_cast<std::size_t>(threads), 0.0);
    steps_ = 0;
  }

  // Discs [first, second) of thread t in a team of `team` threads (even shares if the team is
  // not the size the shares were made for).
  std::pair<int64_t, int64_t> share(int t, int team) const {
    if (static_cast<std::size_t>(team) + 1 != bounds_.size()) return {n_ * t / team, n_ * (t + 1) / team};
    return {bounds_[static_cast<std::size_t>(t)], bounds_[static_cast<std::size_t>(t) + 1]};
  }

  // Seconds thread t spent on its share (waits excluded); called by that thread only.
  void add_busy(int t, int team, double seconds) {
    if (static_cast<std::size_t>(team) + 1 == bounds_.size()) busy_[static_cast<std::size_t>(t)] += seconds;
  }

  // Once per step, outside the parallel regions. Every kEvery steps, moves the bounds halfway
  // towards shares proportional to each thread's measured discs per second, if the slowest
  // thread took more than 3% longer than the fastest.
  void after_step() {
    if (++steps_ < kEvery || busy_.size() < 2) return;
    steps_ = 0;
    const std::size_t threads = busy_.size();
    double slowest = 0.0, fastest = 1e300, total_speed = 0.0;
    std::vector<double>& speed = scratch_;
    speed.assign(threads, 0.0);
    for (std::size_t t = 0; t < threads; ++t) {
      const double size = static_cast<double>(bounds_[t + 1] - bounds_[t]);
      slowest = std::max(slowest, busy_[t]);
      fastest = std::min(fastest, busy_[t]);
      speed[t] = busy_[t] > 0.0 && size > 0.0 ? size / busy_[t] : 0.0;
      total_speed += speed[t];
    }
    std::fill(busy_.begin(), busy_.end(), 0.0);
    if (!(total_speed > 0.0) || slowest < 1.03 * fastest) return;
    for (std::size_t t = 0; t < threads; ++t)
      if (speed[t] <= 0.0) return;  // a thread without work or time: keep what we have
    double cumulative = 0.0;
    for (std::size_t t = 1; t < threads; ++t) {
      cumulative += speed[t - 1] / total_speed;
      const auto target = static_cast<int64_t>(cumulative * static_cast<double>(n_));
      bounds_[t] = std::clamp((bounds_[t] + target) / 2, bounds_[t - 1], n_);
    }
  }

 private:
  static constexpr int kEvery = 16;
  int64_t n_ = 0;
  int steps_ = 0;
  std::vector<int64_t> bounds_;
  std::vector<double> busy_, scratch_;
};

}  // namespace mdem::solver
