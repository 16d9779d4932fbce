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
  std::vector<double> sa;      // max |ü + a_g| [m/s²], absolute acceleration
};

// How long the oscillators are followed: the record and then one period of free vibration
// (the spectrum of the ground motion: a record that stops while the ground still shakes
// leaves the oscillator swinging), or the record only (a run's report: the structure saw
// nothing after the run's last sample).
enum class SpectrumWindow { record_then_free_vibration, record_only };

// For each T solves ü + 2ζωu̇ + ω²u = −a_g(t), ω = 2π/T, from rest, with the exact
// solution for piecewise-linear a_g (Nigam & Jennings 1969; Chopra, Dynamics of
// Structures, table 5.2.1): no period-elongation or damping error at any dt/T. Steps
// are cut to ≤ T/100 only so that peaks between samples are seen (a peak is then
// under-read by at most 1 − cos(π/100) ≈ 5e-4); after the record the
// free vibration is followed for one more period (a_g = 0 there, as acc.at() says) unless
// window is record_only.
// T = 0 gives the rigid oscillator: sd = 0, psa = sa = PGA. 0 ≤ damping < 1.
ResponseSpectrum response_spectrum(const TimeSeries& acc, std::span<const double> periods, double damping = 0.05,
                                   SpectrumWindow window = SpectrumWindow::record_then_free_vibration);

}  // namespace mdem::records
