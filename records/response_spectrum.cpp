// Nigam–Jennings piecewise-exact oscillator stepping for response spectra.
#include "records/response_spectrum.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "records/checks.hpp"
#include "records/scaling.hpp"

namespace mdem::records {
namespace {

// One step of length h maps (u, v, p_i, p_{i+1}) → (u, v) for ü + 2ζωu̇ + ω²u = p,
// p linear in the step (Chopra table 5.2.1 with m = 1, k = ω²).
struct ExactStep {
  double a, b, c, d, ap, bp, cp, dp;

  ExactStep(double omega, double zeta, double h) {
    const double k = omega * omega;
    const double sq = std::sqrt(1 - zeta * zeta);
    const double wd = omega * sq;
    const double e = std::exp(-zeta * omega * h);
    const double s = std::sin(wd * h), co = std::cos(wd * h);
    const double r = zeta / sq;
    a = e * (r * s + co);
    b = e * s / wd;
    c = (2 * zeta / (omega * h) + e * (((1 - 2 * zeta * zeta) / (wd * h) - r) * s - (1 + 2 * zeta / (omega * h)) * co)) / k;
    d = (1 - 2 * zeta / (omega * h) + e * ((2 * zeta * zeta - 1) / (wd * h) * s + 2 * zeta / (omega * h) * co)) / k;
    ap = -e * omega / sq * s;
    bp = e * (co - r * s);
    cp = (-1 / h + e * ((omega / sq + zeta / (h * sq)) * s + co / h)) / k;
    dp = (1 - e * (r * s + co)) / (k * h);
  }

  void advance(double& u, double& v, double p0, double p1) const {
    const double un = a * u + b * v + c * p0 + d * p1;
    const double vn = ap * u + bp * v + cp * p0 + dp * p1;
    u = un;
    v = vn;
  }
};

// The solution is exact at any step; substeps only look for the peak between samples.
// At T/100 a peak is missed by at most 1 − cos(π/100) ≈ 5e-4.
constexpr double substeps_per_period = 100;

struct Peaks {
  double displacement = 0;  // max |u| [m]
  double acceleration = 0;  // max |ü + a_g| = |2ζωu̇ + ω²u| [m/s²], from the equation of motion
};

// Peaks of the oscillator of period T under acc, from rest.
Peaks peaks(const TimeSeries& acc, double T, double zeta, SpectrumWindow window) {
  const double omega = 2 * std::numbers::pi / T;
  const auto& ag = acc.values;
  double u = 0, v = 0;
  Peaks peak;
  const auto record = [&] {
    peak.displacement = std::max(peak.displacement, std::abs(u));
    peak.acceleration = std::max(peak.acceleration, std::abs(2 * zeta * omega * v + omega * omega * u));
  };
  if (ag.size() >= 2) {
    const auto sub = static_cast<std::size_t>(std::max(1.0, std::ceil(acc.dt / (T / substeps_per_period))));
    const ExactStep step(omega, zeta, acc.dt / double(sub));
    for (std::size_t k = 0; k + 1 < ag.size(); ++k) {
      for (std::size_t j = 0; j < sub; ++j) {
        const double p0 = -(ag[k] + (ag[k + 1] - ag[k]) * double(j) / double(sub));
        const double p1 = -(ag[k] + (ag[k + 1] - ag[k]) * double(j + 1) / double(sub));
        step.advance(u, v, p0, p1);
        record();
      }
    }
  }
  if (window == SpectrumWindow::record_only) return peak;
  // Free vibration after the end: its largest excursion comes within one period.
  const ExactStep free_step(omega, zeta, T / substeps_per_period);
  for (int j = 0; j < int(substeps_per_period); ++j) {
    free_step.advance(u, v, 0, 0);
    record();
  }
  return peak;
}

}  // namespace

ResponseSpectrum response_spectrum(const TimeSeries& acc, std::span<const double> periods, double damping,
                                   SpectrumWindow window) {
  if (!(damping >= 0 && damping < 1))
    throw InputError("spectrum.damping: expected a fraction of critical in [0, 1), got " + format_number(damping));
  ResponseSpectrum rs;
  rs.damping = damping;
  for (double T : periods) {
    require_non_negative(T, "spectrum.periods");
    double sd = 0, psa = 0, psv = 0, sa = 0;
    if (T == 0) {
      psa = sa = peak_abs(acc);
    } else {
      const double omega = 2 * std::numbers::pi / T;
      const Peaks p = peaks(acc, T, damping, window);
      sd = p.displacement;
      sa = p.acceleration;
      psv = omega * sd;
      psa = omega * omega * sd;
    }
    rs.period.push_back(T);
    rs.sd.push_back(sd);
    rs.psv.push_back(psv);
    rs.psa.push_back(psa);
    rs.sa.push_back(sa);
  }
  return rs;
}

}  // namespace mdem::records
