// Synthetic ground motions: sine trains (paper Fig. 10 input) and single impulses.
#pragma once
#include "records/time_series.hpp"

namespace mdem::records {

// a(t) = amplitude · r(t) · sin(2π (t − t0)/period + phase) on [t0, t0 + length],
// r rising linearly from 0 to 1 over the ramp, zero after the end.
// Give exactly one of cycles and duration; at most one of ramp_time and ramp_cycles.
// dt = 0 picks period/200 (piecewise-linear error in the peak ≈ (π/200)²/2 ≈ 1e-4).
// If dt does not divide the length, the step is shortened to the next divisor so the
// train keeps its whole length (a train of whole cycles then ends at a zero).
struct SineSpec {
  double amplitude = 0;    // [m/s²], may be negative
  double period = 0;       // [s]
  double cycles = 0;       // number of cycles, or 0 to use duration
  double duration = 0;     // [s], or 0 to use cycles
  double ramp_time = 0;    // [s] linear ramp-up, 0 = none
  double ramp_cycles = 0;  // ramp-up length in cycles, 0 = none
  double phase = 0;        // [rad]
  double dt = 0;           // sampling step [s], 0 = period/200
  double t0 = 0;           // start time [s]
};
TimeSeries make_sine(const SineSpec& spec);

enum class ImpulseShape { rectangular, half_sine, triangular };

// One pulse of the given shape from start to start + duration (triangular peaks at the
// middle, on a sample), zero outside. The series begins at t0 = start, so before it
// at() gives 0.
// dt = 0 picks duration/100; a dt that does not divide duration is shortened as above.
struct ImpulseSpec {
  ImpulseShape shape = ImpulseShape::half_sine;
  double amplitude = 0;  // peak [m/s²]
  double duration = 0;   // [s]
  double start = 0;      // [s]
  double dt = 0;         // [s], 0 = duration/100
};
TimeSeries make_impulse(const ImpulseSpec& spec);

}  // namespace mdem::records
