// What the solver needs to drive its supporting elements: consistent a, v, d on its grid.
#pragma once
#include <vector>

#include "mdem/sampled_motion.hpp"
#include "records/time_series.hpp"

namespace mdem::records {

// The motion the solver is driven by (include/mdem/sampled_motion.hpp): samples at
// t_k = k·dt from t = 0; vel and disp are the exact integrals of the piecewise-linear acc
// (see integrate()), starting from rest; at() integrates exactly between samples too.
using mdem::GroundState;
using mdem::SampledMotion;

// acc resampled (linear) onto k·dt covering [0, acc.end_time()], before acc.t0 zero;
// then, if baseline_correct, baseline_corrected() with its defaults so the ground ends
// at rest where it started (final velocity and displacement zero); then integrated. InputError if dt ≤ 0, if acc starts before t = 0, or if the grid
// would exceed 5·10⁷ samples (use a coarser dt and at()).
SampledMotion prepare_support_motion(const TimeSeries& acc, double dt, bool baseline_correct);

}  // namespace mdem::records
