// What the solver needs to drive its supporting elements: consistent a, v, d on its grid.
#pragma once
#include <vector>

#include "records/time_series.hpp"

namespace mdem::records {

struct GroundState {
  double acc = 0;   // [m/s²]
  double vel = 0;   // [m/s]
  double disp = 0;  // [m]
};

// Samples at t_k = k·dt from t = 0, the solver's clock; vel and disp are the exact
// integrals of the piecewise-linear acc (see integrate()), starting from rest.
struct SampledMotion {
  double dt = 0;  // [s]
  std::vector<double> acc, vel, disp;

  // Between samples: acc linear, vel quadratic, disp cubic — the same piecewise-linear
  // acceleration integrated exactly, so a solver stepping at another dt still sees
  // a, v, d that agree. Before t = 0 the ground is at rest; after the end acc = 0,
  // vel holds its last value and disp moves on with it (vel is 0 after baseline
  // correction).
  GroundState at(double t) const;
  double end_time() const { return acc.empty() ? 0.0 : dt * double(acc.size() - 1); }
};

// acc resampled (linear) onto k·dt covering [0, acc.end_time()], before acc.t0 zero;
// then, if baseline_correct, baseline_corrected() with its defaults so the ground ends
// at rest where it started (final velocity and displacement zero); then integrated. InputError if dt ≤ 0, if acc starts before t = 0, or if the grid
// would exceed 5·10⁷ samples (use a coarser dt and at()).
SampledMotion prepare_support_motion(const TimeSeries& acc, double dt, bool baseline_correct);

}  // namespace mdem::records
