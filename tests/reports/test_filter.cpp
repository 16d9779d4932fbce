// The base shear's low-pass filter against the Gaussian kernel's analytic gain, on sines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reports/filter.hpp"

namespace mdem::reports {
namespace {

// Amplitude of a sine of known frequency in y[k0..k1): least-squares fit of a·sin + b·cos.
double amplitude(const std::vector<double>& y, double dt, double f, std::size_t k0, std::size_t k1) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (std::size_t k = k0; k < k1; ++k) {
    const double w = 2 * std::numbers::pi * f * k * dt, s = std::sin(w), c = std::cos(w);
    ss += s * s, cc += c * c, sc += s * c, ys += y[k] * s, yc += y[k] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

std::vector<double> sine(double f, double dt, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = std::sin(2 * std::numbers::pi * f * k * dt);
  return x;
}

constexpr double dt = 1e-3, fc = 5.0;  // 1 kHz sampling as a run's series; the report's 5 Hz cut-off
constexpr std::size_t n = 8000;        // 8 s
// Away from the padded ends (4σ ≈ 0.11 s): the interior 1–7 s.
constexpr std::size_t k0 = 1000, k1 = 7000;

TEST(LowPass, CutOffIsMinusThreeDecibels) {
  // σ = √(ln 2)/(2π f_c) = 26.50 ms at 5 Hz; the gain there is 1/√2 by construction.
  EXPECT_NEAR(lowpass_sigma(fc), 0.026501036, 1e-9);
  EXPECT_NEAR(lowpass_gain(fc, fc), 1 / std::sqrt(2.0), 1e-12);
  const std::vector<double> y = lowpass(sine(fc, dt, n), dt, fc);
  ASSERT_EQ(y.size(), n);
  // Sampled-kernel aliasing ~exp(−2π²σ²/dt²) and ±4σ truncation (tail weight 6e-5) are far below 1e-3.
  EXPECT_NEAR(amplitude(y, dt, fc, k0, k1), 1 / std::sqrt(2.0), 1e-3);
}

TEST(LowPass, SineWellBelowTheCutOffPassesWithinOnePercent) {
  // 0.5 Hz, a tenth of the cut-off: gain exp(−2π²σ²f²) = 0.99654.
  const std::vector<double> y = lowpass(sine(0.5, dt, n), dt, fc);
  ASSERT_EQ(y.size(), n);
  const double a = amplitude(y, dt, 0.5, k0, k1);
  EXPECT_NEAR(a, 1.0, 0.01);
  EXPECT_NEAR(a, lowpass_gain(fc, 0.5), 1e-3);
  // Zero phase: the filtered sine crosses zero where the input does (at t = 2 s, sample 2000).
  EXPECT_NEAR(y[2000], 0.0, 1e-6);
}

TEST(LowPass, SineWellAboveTheCutOffIsAttenuatedAsTheGainSays) {
  // 15 Hz, three times the cut-off: gain = 2^(−9/2) = 0.04419 (exp(−2π²σ²f²) with f = 3 f_c).
  const double want = lowpass_gain(fc, 15.0);
  EXPECT_NEAR(want, std::pow(2.0, -4.5), 1e-12);
  const std::vector<double> y = lowpass(sine(15.0, dt, n), dt, fc);
  ASSERT_EQ(y.size(), n);
  // Truncation and aliasing errors (< 1e-4 absolute) are under 1 % of 0.044.
  EXPECT_NEAR(amplitude(y, dt, 15.0, k0, k1) / want, 1.0, 0.01);
}

TEST(LowPass, CoarseSamplingGivesNoCurve) {
  // Sampled every 50 ms, coarser than σ = 26.5 ms: nothing the filter would remove is resolved.
  EXPECT_TRUE(lowpass(sine(1.0, 0.05, 200), 0.05, fc).empty());
  EXPECT_TRUE(lowpass({1.0, 2.0}, dt, fc).empty());
}

}  // namespace
}  // namespace mdem::reports
