// Nigam–Jennings recurrence for the response of a damped oscillator to a sampled record.
#include "reports/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mdem::reports {

std::vector<double> spectrum_periods(int count, double t_min, double t_max) {
  std::vector<double> out(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
    out[static_cast<std::size_t>(k)] = t_min * std::pow(t_max / t_min, count > 1 ? double(k) / (count - 1) : 0.0);
  return out;
}

namespace {

// Uniform samples (dt, values); linear interpolation onto the smallest positive step.
void uniform(const std::vector<double>& t, const std::vector<double>& a, double& dt, std::vector<double>& out) {
  const std::size_t n = std::min(t.size(), a.size());
  double dmin = 0, dmax = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const double d = t[k] - t[k - 1];
    if (d <= 0) continue;
    dmin = dmin > 0 ? std::min(dmin, d) : d;
    dmax = std::max(dmax, d);
  }
  dt = dmin;
  if (dmin <= 0) {
    out.clear();
    return;
  }
  if (dmax - dmin <= 1e-6 * dmin) {
    out.assign(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n));
    return;
  }
  const auto steps = static_cast<std::size_t>(std::floor((t[n - 1] - t[0]) / dt)) + 1;
  out.resize(steps);
  std::size_t j = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const double tk = t[0] + static_cast<double>(k) * dt;
    while (j + 2 < n && t[j + 1] < tk) ++j;
    const double span = t[j + 1] - t[j];
    const double w = span > 0 ? std::clamp((tk - t[j]) / span, 0.0, 1.0) : 0.0;
    out[k] = a[j] + w * (a[j + 1] - a[j]);
  }
}

}  // namespace

Spectrum response_spectrum(const std::vector<double>& time, const std::vector<double>& ag, double xi,
                           const std::vector<double>& periods) {
  Spectrum s;
  s.period = periods;
  s.sd.assign(periods.size(), 0.0);
  s.psa.assign(periods.size(), 0.0);
  s.sa.assign(periods.size(), 0.0);
  double dt = 0;
  std::vector<double> a;
  uniform(time, ag, dt, a);
  if (a.size() < 2) return s;

  for (std::size_t p = 0; p < periods.size(); ++p) {
    const double w = 2 * std::numbers::pi / periods[p];
    const double q = std::sqrt(1 - xi * xi);
    const double wd = w * q;
    const double e = std::exp(-xi * w * dt), sn = std::sin(wd * dt), cs = std::cos(wd * dt);
    // Transition matrix A (free response) and load matrix B (linear a_g over the step).
    const double a11 = e * (xi / q * sn + cs), a12 = e * sn / wd;
    const double a21 = -w / q * e * sn, a22 = e * (cs - xi / q * sn);
    const double w2 = w * w, w3 = w2 * w;
    const double c1 = (2 * xi * xi - 1) / (w2 * dt), c2 = 2 * xi / (w3 * dt);
    const double b11 = e * ((c1 + xi / w) * sn / wd + (c2 + 1 / w2) * cs) - c2;
    const double b12 = -e * (c1 * sn / wd + c2 * cs) - 1 / w2 + c2;
    const double b21 = e * ((c1 + xi / w) * (cs - xi / q * sn) - (c2 + 1 / w2) * (wd * sn + xi * w * cs)) + 1 / (w2 * dt);
    const double b22 = -e * (c1 * (cs - xi / q * sn) - c2 * (wd * sn + xi * w * cs)) - 1 / (w2 * dt);
    double u = 0, v = 0, umax = 0, amax = 0;
    for (std::size_t k = 0; k + 1 < a.size(); ++k) {
      const double un = a11 * u + a12 * v + b11 * a[k] + b12 * a[k + 1];
      const double vn = a21 * u + a22 * v + b21 * a[k] + b22 * a[k + 1];
      u = un, v = vn;
      umax = std::max(umax, std::abs(u));
      amax = std::max(amax, std::abs(2 * xi * w * v + w2 * u));  // |ü + a_g| from the equation of motion
    }
    s.sd[p] = umax;
    s.psa[p] = w2 * umax;
    s.sa[p] = amax;
  }
  return s;
}

}  // namespace mdem::reports
