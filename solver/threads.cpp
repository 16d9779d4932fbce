#include "solver/threads.hpp"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mdem::solver {

namespace {

// CPUs a quota allows ("150000 100000" → 2, "max 100000" → none), or 0.
int quota_cpus(double quota, double period) {
  if (!(quota > 0.0) || !(period > 0.0)) return 0;
  return std::max(1, static_cast<int>(std::ceil(quota / period - 1e-9)));
}

int cgroup_v2_quota(const std::string& dir) {
  std::ifstream in(dir + "/cpu.max");
  std::string quota;
  double period = 0.0;
  if (!(in >> quota >> period) || quota == "max") return 0;
  return quota_cpus(std::atof(quota.c_str()), period);
}

int cgroup_v1_quota(const std::string& dir) {
  std::ifstream q(dir + "/cpu.cfs_quota_us"), p(dir + "/cpu.cfs_period_us");
  double quota = 0.0, period = 0.0;
  if (!(q >> quota) || !(p >> period)) return 0;
  return quota_cpus(quota, period);
}

// This process's cgroup v2 path ("0::/user.slice/…"), or "".
std::string own_cgroup() {
  std::ifstream in("/proc/self/cgroup");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("0::", 0) == 0) return line.substr(3);
  return {};
}

std::string rate_text(double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", r);
  return buf;
}

}  // namespace

UsableCores usable_cores(const std::string& cgroup_root) {
  if (const char* env = std::getenv("OMP_NUM_THREADS")) {
    const int n = std::atoi(env);  // "4,2" (nested levels): the first
    if (n > 0) return {n, std::string("OMP_NUM_THREADS=") + env};
  }
  UsableCores out;
  cpu_set_t set;
  CPU_ZERO(&set);
  const int affinity = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
  out.count = std::max(1, affinity);
  out.basis = "affinity mask " + std::to_string(out.count);
  int quota = 0;
  for (const std::string& dir : {cgroup_root, cgroup_root + own_cgroup()}) {
    for (int q : {cgroup_v2_quota(dir), cgroup_v1_quota(dir + "/cpu")})
      if (q > 0) quota = quota > 0 ? std::min(quota, q) : q;
  }
  if (quota > 0 && quota < out.count) {
    out.count = quota;
    out.basis += ", cgroup CPU quota " + std::to_string(quota);
  }
  return out;
}

ThreadGovernor::ThreadGovernor(int max_threads, int start, double window, double probe_every)
    : max_(std::max(1, max_threads)),
      start_(std::clamp(start, 1, std::max(1, max_threads))),
      current_(start_),
      window_(window),
      probe_every_(probe_every) {}

std::optional<int> ThreadGovernor::switch_to(int64_t step, int to, double rate_from, double rate_to) {
  changes_.push_back({step, current_, to, rate_from, rate_to});
  current_ = to;
  return to;
}

std::optional<int> ThreadGovernor::report(int64_t step, int64_t steps, double seconds) {
  if (max_ < 2) return std::nullopt;
  window_seconds_ += seconds;
  window_steps_ += steps;
  since_probe_ += seconds;
  if (window_seconds_ < window_ || window_steps_ <= 0) return std::nullopt;
  const double rate = static_cast<double>(window_steps_) / window_seconds_;
  window_seconds_ = 0.0;
  window_steps_ = 0;
  if (settled_ != 0) {  // a probe's window is done: keep it if it stepped faster
    const int from = settled_;
    settled_ = 0;
    since_probe_ = 0.0;
    if (rate >= 1.05 * settled_rate_) {
      changes_.back().rate_to = rate;
      settled_rate_ = rate;
      backoff_ = 1.0;
      last_probe_down_lost_ = false;
      return std::nullopt;
    }
    changes_.back().rate_to = rate;
    backoff_ = std::min(16.0, backoff_ * 2.0);
    last_probe_down_lost_ = current_ < from;
    return switch_to(step, from, rate, settled_rate_);
  }
  settled_rate_ = rate;
  if (since_probe_ < probe_every_ * backoff_) return std::nullopt;
  since_probe_ = 0.0;
  const bool can_down = current_ > 1, can_up = current_ < max_;
  int to = 0;
  if (can_down && !(last_probe_down_lost_ && can_up)) to = current_ - 1;
  else if (can_up) to = current_ + 1;
  if (to == 0) return std::nullopt;
  settled_ = current_;
  return switch_to(step, to, rate, 0.0);
}

std::string ThreadGovernor::history() const {
  std::ostringstream o;
  o << start_ << (start_ == 1 ? " thread" : " threads") << " from step 0";
  const std::size_t shown = 20;
  const std::size_t first = changes_.size() > shown ? changes_.size() - shown : 0;
  if (first > 0) o << "; " << first << " earlier changes";
  for (std::size_t k = first; k < changes_.size(); ++k) {
    const Change& c = changes_[k];
    o << "; " << c.to << " from step " << c.step << " (" << rate_text(c.rate_from) << " steps/s on " << c.from;
    if (c.rate_to > 0.0) o << ", " << rate_text(c.rate_to) << " on " << c.to;
    o << ")";
  }
  return o.str();
}

}  // namespace mdem::solver
