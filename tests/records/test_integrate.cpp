// Integration of acceleration to velocity and displacement against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "records/generators.hpp"
#include "records/integrate.hpp"

using namespace mdem::records;

namespace {

constexpr double A = 2.0;    // [m/s²]
constexpr double T = 0.5;    // [s]
constexpr double dt = 0.005; // T/100
const double omega = 2 * std::numbers::pi / T;

TimeSeries sampled(double phase) {
  SineSpec s;
  s.amplitude = A;
  s.period = T;
  s.cycles = 10;
  s.dt = dt;
  s.phase = phase;
  return make_sine(s);
}

}  // namespace

// a = A sin ωt: v = A/ω (1 − cos ωt), d = A/ω (t − sin(ωt)/ω).
// integrate() is exact for the linear interpolant; the interpolation error e(t) ≈
// −a''/2 (t − t_k)(t_{k+1} − t) integrates to v_err ≈ −(dt²/12)(a'(t) − a'(0)) and
// d_err ≈ −(dt²/12)(a(t) − a(0) − a'(0)·t). Bounds: |v_err| ≤ Aω dt²/6 and
// |d_err| ≤ (dt²/12)·A(1 + ωt); 10% on top covers the O(dt⁴) terms.
TEST(Integrate, SineMatchesAnalyticVelocityAndDisplacement) {
  const TimeSeries acc = sampled(0.0);
  const VelocityDisplacement vd = integrate(acc);
  const double v_tol = 1.1 * A * omega * dt * dt / 6;
  double worst_v = 0;
  for (std::size_t k = 0; k < acc.size(); ++k) {
    const double t = acc.dt * double(k);
    const double v = A / omega * (1 - std::cos(omega * t));
    const double d = A / omega * (t - std::sin(omega * t) / omega);
    const double d_tol = 1.1 * dt * dt / 12 * A * (1 + omega * t);
    ASSERT_NEAR(vd.velocity.values[k], v, v_tol) << "t = " << t;
    ASSERT_NEAR(vd.displacement.values[k], d, d_tol) << "t = " << t;
    worst_v = std::max(worst_v, std::abs(vd.velocity.values[k] - v));
  }
  // The bound is tight, not vacuous: the worst error is more than half of it.
  EXPECT_GT(worst_v, 0.5 * v_tol);
}

// a = A cos ωt: v = A/ω sin ωt, d = A/ω² (1 − cos ωt), neither drifts. With the error
// terms above: |v_err| ≤ Aω dt²/12, |d_err| ≤ A dt²/6 (+10%). The displacement stays
// bounded, so the integral adds no drift of its own.
TEST(Integrate, CosineHasNoDrift) {
  const TimeSeries acc = sampled(std::numbers::pi / 2);
  const VelocityDisplacement vd = integrate(acc);
  for (std::size_t k = 0; k < acc.size(); ++k) {
    const double t = acc.dt * double(k);
    ASSERT_NEAR(vd.velocity.values[k], A / omega * std::sin(omega * t), 1.1 * A * omega * dt * dt / 12);
    ASSERT_NEAR(vd.displacement.values[k], A / (omega * omega) * (1 - std::cos(omega * t)), 1.1 * A * dt * dt / 6);
  }
  EXPECT_EQ(vd.displacement.after_end, TimeSeries::AfterEnd::hold_last);
}

// A constant acceleration is its own linear interpolant: v = a t, d = a t²/2 exactly
// (round-off over 100 steps: 1e-12).
TEST(Integrate, ConstantAccelerationIsExact) {
  const TimeSeries acc{0.0, 0.01, std::vector<double>(101, 3.0), TimeSeries::AfterEnd::zero};
  const VelocityDisplacement vd = integrate(acc);
  EXPECT_NEAR(vd.velocity.values.back(), 3.0, 1e-12);
  EXPECT_NEAR(vd.displacement.values.back(), 1.5, 1e-12);
}
