// prepare_support_motion: resampled, baseline-corrected, consistent a/v/d for the solver.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mdem/input_error.hpp"
#include "record_files.hpp"
#include "records/generators.hpp"
#include "records/integrate.hpp"
#include "records/readers.hpp"
#include "records/support_motion.hpp"
#include "records/units.hpp"

using namespace mdem::records;
using mdem::records::testing::bundled;

namespace {

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

// Each bundled record at its own step and at a finer solver step: the ground stops
// (final velocity below 1% of the peak — in fact round-off, as the quadratic correction
// integrates exactly) and the three arrays have one length.
TEST(SupportMotion, BundledRecordsStopAtTheEnd) {
  const Record records[] = {read_peer_at2(bundled("ElCentro1940_IELC180.AT2")),
                            read_peer_at2(bundled("LOMAP-A02043.at2")),
                            read_two_column(bundled("Northridge.dat"), acceleration_unit("g"))};
  for (const Record& r : records) {
    for (double dt : {r.dt, 0.002}) {
      const SampledMotion m = prepare_support_motion(r.acceleration, dt, true);
      ASSERT_EQ(m.acc.size(), m.vel.size());
      ASSERT_EQ(m.acc.size(), m.disp.size());
      EXPECT_GE(m.end_time(), r.acceleration.end_time() - 1e-9);
      EXPECT_LT(std::abs(m.vel.back()), 0.01 * max_abs(m.vel)) << r.description << " dt " << dt;
      EXPECT_LT(std::abs(m.vel.back()), 1e-9 * max_abs(m.vel)) << r.description << " dt " << dt;
    }
  }
}

// Without correction, on the record's own grid, the arrays are integrate()'s exactly.
TEST(SupportMotion, UncorrectedOnOwnGridIsTheIntegral) {
  const Record r = read_peer_at2(bundled("LOMAP-A02043.at2"));
  const SampledMotion m = prepare_support_motion(r.acceleration, r.dt, false);
  const VelocityDisplacement vd = integrate(r.acceleration);
  ASSERT_EQ(m.acc, r.acceleration.values);
  EXPECT_EQ(m.vel, vd.velocity.values);
  EXPECT_EQ(m.disp, vd.displacement.values);
}

// at(): d and v are the exact integrals of the piecewise-linear a, so a central
// difference of d reproduces v to O(h²)·|jerk| (h = 1e-5 s: ≈ 1e-10 · 1e4 m/s³ ≪ 1e-7)
// and of v reproduces a except across a sample, where a has a kink. At samples at()
// returns the arrays (round-off of t/dt).
TEST(SupportMotion, AtIsConsistentBetweenSamples) {
  const Record r = read_peer_at2(bundled("ElCentro1940_IELC180.AT2"));
  const SampledMotion m = prepare_support_motion(r.acceleration, 0.01, true);
  const double h = 1e-5;
  for (double t : {1.234, 2.1537, 10.0042, 25.5555}) {
    const GroundState s = m.at(t), before = m.at(t - h), after = m.at(t + h);
    EXPECT_NEAR((after.disp - before.disp) / (2 * h), s.vel, 1e-7) << t;
    EXPECT_NEAR((after.vel - before.vel) / (2 * h), s.acc, 1e-6) << t;
  }
  const GroundState at_sample = m.at(0.01 * 300);
  EXPECT_NEAR(at_sample.acc, m.acc[300], 1e-9);
  EXPECT_NEAR(at_sample.vel, m.vel[300], 1e-12);
  EXPECT_NEAR(at_sample.disp, m.disp[300], 1e-12);
  // Before the start the ground is at rest; after the end it has stopped where it is.
  const GroundState early = m.at(-1.0), late = m.at(m.end_time() + 5.0);
  EXPECT_EQ(early.acc, 0.0);
  EXPECT_EQ(early.disp, 0.0);
  EXPECT_EQ(late.acc, 0.0);
  EXPECT_NEAR(late.disp, m.disp.back(), 1e-9 * max_abs(m.disp));  // v_end is round-off
}

// A delayed impulse (t0 > 0) starts from rest; the grid begins at t = 0.
TEST(SupportMotion, DelayedImpulseStartsAtRest) {
  ImpulseSpec s;
  s.shape = ImpulseShape::half_sine;
  s.amplitude = 5;
  s.duration = 0.1;
  s.start = 0.2;
  const SampledMotion m = prepare_support_motion(make_impulse(s), 0.001, false);
  EXPECT_EQ(m.acc.front(), 0.0);
  EXPECT_EQ(m.vel[199], 0.0);
  // Velocity step 2AD/π; linear resampling at the impulse's own step 0.001 is exact on
  // its samples and the trapezoid error is π/60000·A·D (see the impulse test), +10%.
  EXPECT_NEAR(m.vel.back(), 2 * 5 * 0.1 / std::numbers::pi, 1.1 * std::numbers::pi / 60000 * 5 * 0.1);
}

TEST(SupportMotion, RejectsBadStepAndNegativeStart) {
  const TimeSeries acc{0, 0.01, {0, 1, 0}, TimeSeries::AfterEnd::zero};
  EXPECT_THROW(prepare_support_motion(acc, 0.0, true), mdem::InputError);
  TimeSeries early = acc;
  early.t0 = -1;
  EXPECT_THROW(prepare_support_motion(early, 0.01, true), mdem::InputError);
  EXPECT_THROW(prepare_support_motion(acc, 1e-12, true), mdem::InputError);  // 2e10 samples
}

// The last sample belongs to the record (docs/records.md): at end_time() the solver reads it,
// not the after-end 0 (issue 15: every record's last sample was read as 0). Just before it
// the value is on the last interval's line; just after it the ground is at rest.
TEST(SupportMotion, LastSampleIsReadAtTheEndTime) {
  const TimeSeries acc{0, 0.01, {0.0, 1.0, 2.0, 3.0}, TimeSeries::AfterEnd::zero};
  const SampledMotion m = prepare_support_motion(acc, 0.01, false);
  ASSERT_EQ(m.acc.size(), 4u);
  const double end = m.end_time();
  // t = 3·0.01 computed another way than end_time() lies within round-off of it.
  for (double t : {end, 0.01 + 0.01 + 0.01, end * (1 - 1e-15), end * (1 + 1e-15)}) {
    EXPECT_NEAR(m.acc_at(t), 3.0, 1e-12) << t;
    EXPECT_NEAR(m.vel_at(t), m.vel.back(), 1e-12) << t;
    EXPECT_NEAR(m.disp_at(t), m.disp.back(), 1e-12) << t;
    EXPECT_NEAR(m.at(t).acc, 3.0, 1e-12) << t;
  }
  // 1 ms before the end: a = 100 t is linear, 2.9 to round-off.
  EXPECT_NEAR(m.acc_at(end - 0.001), 2.9, 1e-12);
  EXPECT_NEAR(m.at(end - 0.001).acc, 2.9, 1e-12);
  // After the end (by more than round-off): at rest.
  EXPECT_EQ(m.acc_at(end + 1e-6), 0.0);
  EXPECT_EQ(m.at(end + 1e-6).acc, 0.0);
  // A single sample at t = 0 is the record there.
  const SampledMotion one = prepare_support_motion(TimeSeries{0, 0.01, {2.5}, TimeSeries::AfterEnd::zero}, 0.01, false);
  EXPECT_EQ(one.acc_at(0.0), 2.5);
  EXPECT_EQ(one.acc_at(1e-6), 0.0);
}

// The same on the bundled records, whose last samples are not zero: the solver reads the
// file's last value at the last sample time.
TEST(SupportMotion, BundledRecordsEndOnTheirLastValue) {
  for (const char* name : {"ElCentro1940_IELC180.AT2", "LOMAP-A02043.at2"}) {
    const Record r = read_peer_at2(bundled(name));
    ASSERT_NE(r.acceleration.values.back(), 0.0) << name;
    const SampledMotion m = prepare_support_motion(r.acceleration, r.dt, false);
    const double last_time = r.dt * double(r.npts - 1);
    EXPECT_NEAR(m.acc_at(last_time), r.acceleration.values.back(), 1e-12) << name;
    // A tenth of a step before: 0.9·last + 0.1·second-to-last.
    const auto& v = r.acceleration.values;
    EXPECT_NEAR(m.acc_at(last_time - 0.1 * r.dt), 0.9 * v[v.size() - 1] + 0.1 * v[v.size() - 2], 1e-9) << name;
  }
}
