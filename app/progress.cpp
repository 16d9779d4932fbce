// Progress line for long runs (see progress.hpp).
#include "app/progress.hpp"

#include <unistd.h>

#include <cmath>

namespace mdem::app {

bool progress_wanted(bool quiet) { return !quiet && isatty(fileno(stderr)) != 0; }

void print_progress(const solver::Progress& p) {
  const double left = p.steps_per_second > 0 ? static_cast<double>(p.total_steps - p.step) / p.steps_per_second : 0.0;
  const int eta = static_cast<int>(std::lround(left));
  std::fprintf(stderr, "\r  step %lld/%lld  t = %.4f/%.4f s  %.0f steps/s  ETA %d:%02d  cracks %lld   ",
               static_cast<long long>(p.step), static_cast<long long>(p.total_steps), p.time, p.end_time,
               p.steps_per_second, eta / 60, eta % 60, static_cast<long long>(p.cracks));
  std::fflush(stderr);
}

void end_progress_line() { std::fprintf(stderr, "\n"); }

}  // namespace mdem::app
