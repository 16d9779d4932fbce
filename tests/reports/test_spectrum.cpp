// Response spectrum against the closed-form steady state of a damped oscillator under a sine.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reports/spectrum.hpp"

namespace mdem::reports {
namespace {

// ü + 2ξωu̇ + ω²u = −a0 sin(Ωt): steady amplitude a0/ω² / sqrt((1−r²)² + (2ξr)²), r = Ω/ω.
// The sine is ramped up over 20 s with a raised cosine (smooth, so that hardly any free
// vibration is excited; a linear ramp's kink overshoots by 0.7%), and runs
// to 60 s: the maximum is then the steady amplitude. Nigam–Jennings is exact for
// piecewise-linear input; at 400 samples per period the chord error is (π/400)²/2 ≈ 3e-5
// of a0, and what the ramp leaves of the transient stays below 1e-3.
TEST(Spectrum, SineSteadyStateAmplitude) {
  const double a0 = 2.0, Tin = 0.5, dt = Tin / 400, xi = 0.05, ramp = 20.0;
  std::vector<double> t, a;
  for (int k = 0; k <= static_cast<int>(60 / dt); ++k) {
    t.push_back(k * dt);
    const double env = k * dt < ramp ? 0.5 * (1 - std::cos(std::numbers::pi * k * dt / ramp)) : 1.0;
    a.push_back(a0 * env * std::sin(2 * std::numbers::pi * k * dt / Tin));
  }
  for (double T : {0.1, 0.3, 0.5, 1.0, 2.0}) {
    const Spectrum s = response_spectrum(t, a, xi, {T});
    const double w = 2 * std::numbers::pi / T, r = T / Tin;
    const double amp = a0 / (w * w) / std::sqrt((1 - r * r) * (1 - r * r) + (2 * xi * r) * (2 * xi * r));
    EXPECT_NEAR(s.sd[0] / amp, 1.0, 1e-3) << "T = " << T;
    EXPECT_NEAR(s.psa[0], w * w * s.sd[0], 1e-12 * s.psa[0]);
  }
}

// A very stiff oscillator follows the ground: Sa → PGA as T → 0.
TEST(Spectrum, RigidLimitIsPga) {
  const double dt = 0.001;
  std::vector<double> t, a;
  for (int k = 0; k <= 2000; ++k) {
    t.push_back(k * dt);
    a.push_back(3.0 * std::sin(2 * std::numbers::pi * k * dt) * std::exp(-k * dt));
  }
  double pga = 0;
  for (double v : a) pga = std::max(pga, std::abs(v));
  const Spectrum s = response_spectrum(t, a, 0.05, {0.005});
  EXPECT_NEAR(s.sa[0] / pga, 1.0, 5e-3);
  EXPECT_NEAR(s.psa[0] / pga, 1.0, 5e-3);
}

// Uneven samples are resampled onto the smallest step and give the same answer.
TEST(Spectrum, UnevenSamplesResampled) {
  std::vector<double> t, a, tu, au;
  for (int k = 0; k <= 4000; ++k) {
    const double tk = k * 0.0005;
    t.push_back(tk);
    a.push_back(std::sin(2 * std::numbers::pi * tk / 0.4));
    if (k % 2 == 0 || k < 10) tu.push_back(tk), au.push_back(a.back());
  }
  const Spectrum even = response_spectrum(t, a, 0.05, {0.4});
  const Spectrum uneven = response_spectrum(tu, au, 0.05, {0.4});
  EXPECT_NEAR(uneven.sd[0] / even.sd[0], 1.0, 2e-3);
}

TEST(Spectrum, PeriodsLogSpaced) {
  const std::vector<double> p = spectrum_periods(5, 0.1, 10);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_NEAR(p[0], 0.1, 1e-15);
  EXPECT_NEAR(p[2], 1.0, 1e-12);
  EXPECT_NEAR(p[4], 10, 1e-12);
}

}  // namespace
}  // namespace mdem::reports
