// Elastic response spectrum of a ground acceleration (single-degree-of-freedom oscillators).
#pragma once
#include <span>
#include <vector>

#include "records/time_series.hpp"

namespace mdem::records {

struct ResponseSpectrum {
  double damping = 0.05;       // ζ, fraction of critical
  std::vector<double> period;  // T [s]
  std::vector<double> sd;      // max |u| [m], relative displacement
  std::vector<double> psv;     // ω·sd [m/s]
  std::vector<double> psa;     // ω²·sd [m/s²], pseudo-acceleration
};

// For each T solves ü + 2ζωu̇ + ω²u = −a_g(t), ω = 2π/T, from rest, with the exact
// solution for piecewise-linear a_g (Nigam & Jennings 1969; Chopra, Dynamics of
// Structures, table 5.2.1): no period-elongation or damping error at any dt/T. Steps
// are cut to ≤ T/100 only so that peaks between samples are seen (a peak is then
// under-read by at most 1 − cos(π/100) ≈ 5e-4); after the record the
// free vibration is followed for one more period (a_g = 0 there, as acc.at() says).
// T = 0 gives the rigid oscillator: sd = 0, psa = PGA. 0 ≤ damping < 1.
ResponseSpectrum response_spectrum(const TimeSeries& acc, std::span<const double> periods, double damping = 0.05);

}  // namespace mdem::records
