// A run's sampled ground acceleration → records::TimeSeries → records::response_spectrum.
#include "reports/spectrum.hpp"

#include <algorithm>
#include <cmath>

#include "records/interpolate.hpp"
#include "records/response_spectrum.hpp"

namespace mdem::reports {

std::vector<double> spectrum_periods(int count, double t_min, double t_max) {
  std::vector<double> out(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
    out[static_cast<std::size_t>(k)] = t_min * std::pow(t_max / t_min, count > 1 ? double(k) / (count - 1) : 0.0);
  return out;
}

namespace {

// The samples as a uniform series: as they are when evenly spaced, else linearly
// interpolated onto the smallest positive step. Empty when there is no positive step.
records::TimeSeries uniform(const std::vector<double>& t, const std::vector<double>& a) {
  const std::size_t n = std::min(t.size(), a.size());
  double dmin = 0, dmax = 0;
  bool increasing = true;
  for (std::size_t k = 1; k < n; ++k) {
    const double d = t[k] - t[k - 1];
    if (d <= 0) {
      increasing = false;
      continue;
    }
    dmin = dmin > 0 ? std::min(dmin, d) : d;
    dmax = std::max(dmax, d);
  }
  records::TimeSeries ts;
  if (dmin <= 0) return ts;
  ts.t0 = t[0];
  ts.dt = dmin;
  if (increasing && dmax - dmin <= 1e-6 * dmin) {
    ts.values.assign(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n));
    return ts;
  }
  // Strictly increasing abscissae for the interpolation: repeated or backward times dropped.
  std::vector<double> x{t[0]}, y{a[0]};
  for (std::size_t k = 1; k < n; ++k)
    if (t[k] > x.back()) x.push_back(t[k]), y.push_back(a[k]);
  const auto steps = static_cast<std::size_t>(std::floor((x.back() - x.front()) / dmin)) + 1;
  std::vector<double> grid(steps);
  for (std::size_t k = 0; k < steps; ++k) grid[k] = x.front() + static_cast<double>(k) * dmin;
  ts.values = records::interpolate(x, y, grid, records::Interpolation::linear);
  return ts;
}

}  // namespace

Spectrum response_spectrum(const std::vector<double>& time, const std::vector<double>& ag, double xi,
                           const std::vector<double>& periods) {
  Spectrum s;
  s.period = periods;
  const records::TimeSeries acc = uniform(time, ag);
  if (acc.size() < 2) {
    s.sd.assign(periods.size(), 0.0);
    s.psa.assign(periods.size(), 0.0);
    s.sa.assign(periods.size(), 0.0);
    return s;
  }
  records::ResponseSpectrum rs = records::response_spectrum(acc, periods, xi, records::SpectrumWindow::record_only);
  s.sd = std::move(rs.sd);
  s.psa = std::move(rs.psa);
  s.sa = std::move(rs.sa);
  return s;
}

}  // namespace mdem::reports
