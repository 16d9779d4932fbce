// Elastic response spectrum of a run's ground acceleration series: records/' spectrum
// (Nigam & Jennings 1969, exact for piecewise-linear input) on the samples of run.h5.
#pragma once
#include <vector>

namespace mdem::reports {

struct Spectrum {
  std::vector<double> period;  // s
  std::vector<double> sd;      // m, max |u| relative displacement
  std::vector<double> psa;     // m/s², pseudo-spectral acceleration ω²·Sd
  std::vector<double> sa;      // m/s², max |ü + a_g| absolute acceleration
};

// Periods from 0.02 s to 4 s, log-spaced (the range engineers read design spectra on).
std::vector<double> spectrum_periods(int count = 120, double t_min = 0.02, double t_max = 4.0);

// SDOF ü + 2ξωu̇ + ω²u = −a_g(t) from rest, for each period (records::response_spectrum),
// peaks within the run only (SpectrumWindow::record_only: nothing shook the structure after).
// The record is resampled to its smallest time step when the samples are not evenly
// spaced. damping ξ, e.g. 0.05.
Spectrum response_spectrum(const std::vector<double>& time, const std::vector<double>& ground_acceleration,
                           double damping, const std::vector<double>& periods);

}  // namespace mdem::reports
