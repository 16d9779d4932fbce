// Scaling, resampling and baseline correction, on sines and on the bundled records.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mdem/input_error.hpp"
#include "record_files.hpp"
#include "records/baseline.hpp"
#include "records/generators.hpp"
#include "records/integrate.hpp"
#include "records/readers.hpp"
#include "records/resample.hpp"
#include "records/scaling.hpp"
#include "records/units.hpp"

using namespace mdem::records;
using mdem::records::testing::bundled;

namespace {

std::vector<Record> bundled_records() {
  return {read_peer_at2(bundled("ElCentro1940_IELC180.AT2")), read_peer_at2(bundled("LOMAP-A02043.at2")),
          read_two_column(bundled("Northridge.dat"), acceleration_unit("g"))};
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

TEST(Scaling, ToTargetPgaGivesThatPga) {
  const Record r = read_peer_at2(bundled("ElCentro1940_IELC180.AT2"));
  const double target = 0.5 * standard_gravity;
  // One multiplication per value: relative round-off 2 ulp.
  EXPECT_NEAR(peak_abs(scaled_to_pga(r.acceleration, target)), target, 1e-15 * target);
  EXPECT_NEAR(peak_abs(scaled(r.acceleration, -2.0)), 2 * peak_abs(r.acceleration), 1e-15 * target);
  const TimeSeries zeros{0, 0.01, std::vector<double>(10, 0.0), TimeSeries::AfterEnd::zero};
  EXPECT_THROW(scaled_to_pga(zeros, target), mdem::InputError);
  EXPECT_THROW(scaled_to_pga(r.acceleration, -1.0), mdem::InputError);
}

// A sine sampled at T/200 resampled to an unrelated step. Linear: the error is the
// interpolation error of the original samples, ≤ A(ω dt)²/8 = A·π²/80000 ≈ 1.2e-4·A.
// Cubic spline: O(dt⁴) inside, ≈ A(ω dt)⁴/384 ≈ 1e-8·A; the natural end condition
// (a'' = 0) is right for a sine that starts and ends at a zero, so 1e-6·A covers it.
TEST(Resample, PreservesASine) {
  const double A = 1.5, T = 0.4;
  SineSpec s;
  s.amplitude = A;
  s.period = T;
  s.cycles = 3;
  s.dt = T / 200;
  const TimeSeries ts = make_sine(s);
  const double omega = 2 * std::numbers::pi / T;
  for (auto [method, tol] : {std::pair{Interpolation::linear, A * std::pow(omega * s.dt, 2) / 8},
                             std::pair{Interpolation::cubic_spline, 1e-6 * A}}) {
    const TimeSeries r = resampled(ts, 0.00137, method);
    EXPECT_NEAR(r.dt, 0.00137, 0.0);
    EXPECT_GE(r.end_time(), ts.end_time() - 1e-12);  // the grid covers the record
    EXPECT_LT(r.end_time(), ts.end_time() + r.dt);
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double t = r.dt * double(k);
      const double exact = t <= ts.end_time() ? A * std::sin(omega * t) : 0.0;
      ASSERT_NEAR(r.values[k], exact, tol) << "t = " << t;
    }
  }
}

// On the record's own grid linear resampling returns the samples (round-off of
// t0 + k·dt only).
TEST(Resample, SameStepReturnsTheSamples) {
  const Record r = read_peer_at2(bundled("ElCentro1940_IELC180.AT2"));
  const TimeSeries same = resampled(r.acceleration, r.dt);
  ASSERT_EQ(same.size(), r.acceleration.size());
  for (std::size_t k = 0; k < same.size(); ++k) ASSERT_NEAR(same.values[k], r.acceleration.values[k], 1e-12);
}

// The brief's criterion: after correction the final velocity is below 1% of the peak
// velocity. The default pins the end velocity (and displacement) to zero up to
// round-off, so the bound is met with a wide margin. PEER's records are already
// processed (they end at rest already), so the correction must leave them nearly
// intact: PGA and peak velocity change by less than 0.1% (the pinned quadratic is
// proportional to the tiny end values; 1e-4 is what it does), and the final
// displacement stays below 1% of the peak displacement.
TEST(Baseline, FinalVelocityOfBundledRecordsBelowOnePercentOfPeak) {
  for (const Record& r : bundled_records()) {
    const TimeSeries corrected = baseline_corrected(r.acceleration);
    const VelocityDisplacement before = integrate(r.acceleration), after = integrate(corrected);
    const auto& v = after.velocity.values;
    const auto& d = after.displacement.values;
    EXPECT_LT(std::abs(v.back()), 0.01 * max_abs(v)) << r.description;
    EXPECT_LT(std::abs(d.back()), 0.01 * max_abs(d)) << r.description;
    EXPECT_NEAR(peak_abs(corrected) / peak_abs(r.acceleration), 1.0, 1e-3) << r.description;
    EXPECT_NEAR(max_abs(v) / max_abs(before.velocity.values), 1.0, 1e-3) << r.description;
  }
}

// A constant offset c on whole sine cycles makes a velocity trend c·t. Order 1 without
// the displacement condition (the line through the end velocities) removes exactly
// that. Round-off: 1e-12.
TEST(Baseline, LinearOrderRemovesAConstantOffset) {
  SineSpec s;
  s.amplitude = 1;
  s.period = 0.5;
  s.cycles = 4;
  s.dt = 0.005;
  const TimeSeries clean = make_sine(s);
  TimeSeries offset = clean;
  for (double& a : offset.values) a += 0.03;
  const TimeSeries corrected = baseline_corrected(offset, {.order = 1, .zero_final_displacement = false});
  for (std::size_t k = 0; k < clean.size(); ++k) ASSERT_NEAR(corrected.values[k], clean.values[k], 1e-12);
}

// The default (quadratic velocity, both ends pinned) removes exactly a linear
// acceleration drift c0 + c1·t added to a motion that ends at rest where it started
// (a cosine: v = A/ω sin ωt, d = A/ω²(1 − cos ωt) both return to 0 after whole
// cycles).
TEST(Baseline, DefaultRemovesALinearAccelerationDrift) {
  SineSpec s;
  s.amplitude = 1;
  s.period = 0.5;
  s.cycles = 4;
  s.dt = 0.005;
  s.phase = std::numbers::pi / 2;
  const TimeSeries clean = make_sine(s);
  TimeSeries drifting = clean;
  for (std::size_t k = 0; k < drifting.size(); ++k) drifting.values[k] += 0.05 - 0.02 * clean.dt * double(k);
  const TimeSeries corrected = baseline_corrected(drifting);
  // The clean cosine's own end velocity and displacement vanish too: its integration
  // errors (dt²/12)·Aω sin ωt and (dt²/12)·A(cos ωt − 1) are zero after whole cycles,
  // so only round-off is left to correct.
  for (std::size_t k = 0; k < clean.size(); ++k) ASSERT_NEAR(corrected.values[k], clean.values[k], 1e-10);
  const VelocityDisplacement vd = integrate(corrected);
  EXPECT_NEAR(vd.velocity.values.back(), 0.0, 1e-12);
  EXPECT_NEAR(vd.displacement.values.back(), 0.0, 1e-12);
}

// Higher orders (free coefficients fitted by least squares) also bring the final
// velocity and displacement to (nearly) zero: to the trapezoid error of a polynomial
// correction of degree ≥ 2, ≪ 1e-3 of the peak.
TEST(Baseline, HigherOrdersAlsoStopTheGround) {
  const Record r = read_peer_at2(bundled("LOMAP-A02043.at2"));
  for (int order : {2, 3, 4, 6}) {
    for (bool pin_d : {false, true}) {
      const auto vd = integrate(baseline_corrected(r.acceleration, {.order = order, .zero_final_displacement = pin_d}));
      EXPECT_LT(std::abs(vd.velocity.values.back()), 1e-3 * max_abs(vd.velocity.values)) << "order " << order;
      if (pin_d) {
        EXPECT_LT(std::abs(vd.displacement.values.back()), 1e-3 * max_abs(vd.displacement.values)) << "order " << order;
      }
    }
  }
  EXPECT_THROW(baseline_corrected(r.acceleration, {.order = 0}), mdem::InputError);
  EXPECT_THROW(baseline_corrected(r.acceleration, {.order = 7}), mdem::InputError);
  EXPECT_THROW(baseline_corrected(r.acceleration, {.order = 1, .zero_final_displacement = true}), mdem::InputError);
}
