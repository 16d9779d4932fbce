// Baseline correction: remove a polynomial trend of the velocity so the ground stops.
#pragma once
#include "records/time_series.hpp"

namespace mdem::records {

struct BaselineOptions {
  int order = 2;  // degree of the velocity polynomial p, 1 … 6
  // Also pin the final displacement to zero (needs order ≥ 2). Processed records
  // (PEER's are high-pass filtered) end at rest where they started; a free fit would
  // put a permanent offset of centimetres into them.
  bool zero_final_displacement = true;
};

// Integrates acc to v and d (integrate(), from rest), then finds the polynomial
//   p(τ) = Σ_{k=1..order} c_k τ^k,   τ = (t − t0)/(t_end − t0),   p(0) = 0,
// that is closest to v in least squares subject to p(1) = v_end and, if asked,
// (t_end − t0)·∫₀¹ p dτ = d_end; returns a − dp/dt. The corrected velocity then starts
// and ends at zero (and the displacement ends at zero), exactly for order ≤ 2 where
// dp/dt is linear and integrate() is exact for it, to O(dt²) for higher orders.
// The default (order 2, both ends pinned) has no free coefficient: it removes exactly
// any quadratic velocity trend (constant and linear acceleration offsets) and, on a
// record that already ends at rest, changes almost nothing. Higher orders fit the rest.
// Solved as the KKT normal equations of the constrained least squares (GSL LU).
TimeSeries baseline_corrected(const TimeSeries& acc, const BaselineOptions& options = {});

}  // namespace mdem::records
