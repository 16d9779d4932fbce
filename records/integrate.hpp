// Integration of a sampled acceleration to ground velocity and displacement.
#pragma once
#include "records/time_series.hpp"

namespace mdem::records {

struct VelocityDisplacement {
  TimeSeries velocity;      // [m/s], after_end = hold_last, starts at 0
  TimeSeries displacement;  // [m],   after_end = hold_last, starts at 0
};

// Exact integrals of the piecewise-linear acceleration that acc.at() describes, from
// rest at acc.t0:  v[k+1] = v[k] + dt (a[k] + a[k+1]) / 2,
//                  d[k+1] = d[k] + dt v[k] + dt² (2 a[k] + a[k+1]) / 6.
// Velocity and displacement are hold_last, so after the end the ground keeps its last
// velocity: drift-free only if that is zero (see baseline_corrected()).
VelocityDisplacement integrate(const TimeSeries& acc);

// Trapezoidal running integral of any series, from `initial` at ts.t0 (hold_last).
TimeSeries cumulative_trapezoid(const TimeSeries& ts, double initial = 0);

}  // namespace mdem::records
