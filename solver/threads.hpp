// How many threads a run uses (issue 17): the cores this process may use, and a governor that
// changes the count while the run goes on when fewer threads step faster (a core taken by
// another process makes every barrier of a step wait for a descheduled thread: measured 10×
// slower on 2 threads than on 1 with one other CPU-bound process, docs/performance.md).
// Results do not depend on the count (every pair writes only its own result and every disc
// sums its pairs in a fixed order), so the governor changes speed, never the answer.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mdem::solver {

struct UsableCores {
  int count = 1;
  std::string basis;  // e.g. "OMP_NUM_THREADS=3", "affinity mask 2, cgroup quota 1.5 CPUs"
};

// OMP_NUM_THREADS when it is set to a positive integer (its first entry); else the CPUs in this
// process's affinity mask, bounded by a cgroup CPU quota (v2 cpu.max, v1 cpu.cfs_quota_us,
// rounded up); at least 1. `cgroup_root` is for tests.
UsableCores usable_cores(const std::string& cgroup_root = "/sys/fs/cgroup");

// Decides the thread count from measured step rates. The run loop reports each stretch of steps
// it ran at the current count (steps, wall seconds); once a window of at least `window` seconds
// has been measured, the governor may ask for another count:
//  - after its first window, then every `probe_every` seconds (doubling, up to 16×, each time a probe loses) it tries a
//    neighbouring count for one window, one fewer first, one more when one fewer lost or is
//    not possible;
//  - it keeps the probed count if it stepped ≥ 5% faster than the count it came from, else it
//    goes back.
class ThreadGovernor {
 public:
  struct Change {
    int64_t step;
    int from, to;
    double rate_from, rate_to;  // steps per second measured at each count (0: not measured)
  };
  ThreadGovernor(int max_threads, int start, double window = 2.0, double probe_every = 20.0);
  int threads() const { return current_; }
  // Steps run at threads() over `seconds` of wall time, ending at step `step`. Returns the count
  // to use from now on when it changes.
  std::optional<int> report(int64_t step, int64_t steps, double seconds);
  const std::vector<Change>& changes() const { return changes_; }
  // "2 threads from step 0; 1 from step 4200 (1.3e+04 vs 1.1e+05 steps/s)": for /meta and stderr.
  std::string history() const;

 private:
  std::optional<int> switch_to(int64_t step, int to, double rate_from, double rate_to);
  int max_, start_, current_;
  double window_, probe_every_, backoff_ = 1.0;
  double window_seconds_ = 0.0, since_probe_ = 1e300;  // the first probe right after the first window
  int64_t window_steps_ = 0;
  double settled_rate_ = 0.0;  // last full window at the settled count
  int settled_ = 0;            // the count a probe came from (0: not probing)
  bool last_probe_down_lost_ = false;
  std::vector<Change> changes_;
};

}  // namespace mdem::solver
