// Sine trains and impulses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mdem/input_error.hpp"
#include "records/generators.hpp"
#include "records/integrate.hpp"
#include "records/scaling.hpp"

using namespace mdem::records;
using std::numbers::pi;

TEST(Sine, WholeCyclesEndAtZeroWithAskedStep) {
  SineSpec s;
  s.amplitude = 9.8;
  s.period = 0.2;
  s.cycles = 5;
  s.dt = 0.001;
  const TimeSeries ts = make_sine(s);
  EXPECT_EQ(ts.size(), 1001u);
  EXPECT_NEAR(ts.dt, 0.001, 1e-15);          // 1.0 / 1000: 1 ulp
  EXPECT_NEAR(ts.end_time(), 1.0, 1e-12);     // 1000 · dt, a few ulps
  EXPECT_NEAR(ts.values.back(), 0.0, 1e-12);  // 9.8·sin(10π) ≈ 9.8·1e-15
  // Sample 50 is t = T/4: the crest.
  EXPECT_NEAR(ts.values[50], 9.8, 1e-12);
  EXPECT_EQ(ts.at(1.5), 0.0);  // zero after the end
}

TEST(Sine, StepThatDoesNotDivideIsShortened) {
  SineSpec s;
  s.amplitude = 1;
  s.period = 1;
  s.duration = 1;
  s.dt = 0.3;
  const TimeSeries ts = make_sine(s);
  EXPECT_EQ(ts.size(), 5u);            // ceil(1/0.3) = 4 steps
  EXPECT_NEAR(ts.dt, 0.25, 1e-15);     // exactly representable
  EXPECT_NEAR(ts.end_time(), 1.0, 1e-15);
}

TEST(Sine, RampRisesLinearly) {
  SineSpec s;
  s.amplitude = 2;
  s.period = 1;
  s.cycles = 4;
  s.ramp_cycles = 2;
  s.dt = 0.01;
  const TimeSeries ts = make_sine(s);
  // At t = 0.25 (a crest), the ramp is 0.25/2: a = 2·0.125. Round-off only: 1e-12.
  EXPECT_NEAR(ts.at(0.25), 0.25, 1e-12);
  EXPECT_NEAR(ts.at(1.25), 2 * 1.25 / 2, 1e-12);
  EXPECT_NEAR(ts.at(3.25), 2.0, 1e-12);  // ramp over
}

TEST(Sine, InvalidSpecsAreInputErrors) {
  SineSpec s;
  s.amplitude = 1;
  s.period = 0.2;
  EXPECT_THROW(make_sine(s), mdem::InputError);  // neither cycles nor duration
  s.cycles = 2;
  s.duration = 1;
  EXPECT_THROW(make_sine(s), mdem::InputError);  // both
  s.duration = 0;
  s.period = -1;
  EXPECT_THROW(make_sine(s), mdem::InputError);
}

// Pulse areas: the velocity change the pulse imparts. Rectangular and triangular are
// piecewise linear, so the trapezoid is exact (1e-12 is round-off over 100 steps); a
// half-sine's trapezoid error is (dt²/12)·|a'(D) − a'(0)| = (dt²/12)·2πA/D
// = π/60000·A·D ≈ 5.2e-5·A·D at dt = D/100 (+10% for higher-order terms).
TEST(Impulse, AreasOfTheThreeShapes) {
  const double A = 3.0, D = 0.2;
  const struct {
    ImpulseShape shape;
    double area, tol;
  } cases[] = {{ImpulseShape::rectangular, A * D, 1e-12},
               {ImpulseShape::triangular, A * D / 2, 1e-12},
               {ImpulseShape::half_sine, 2 * A * D / pi, 1.1 * pi / 60000 * A * D}};
  for (const auto& c : cases) {
    ImpulseSpec s;
    s.shape = c.shape;
    s.amplitude = A;
    s.duration = D;
    s.start = 0.5;
    const TimeSeries ts = make_impulse(s);
    EXPECT_NEAR(ts.t0, 0.5, 0.0);
    EXPECT_NEAR(integrate(ts).velocity.values.back(), c.area, c.tol);
    EXPECT_NEAR(peak_abs(ts), A, 1e-12);  // the apex lies on a sample
    EXPECT_EQ(ts.at(0.49), 0.0);
    EXPECT_EQ(ts.at(0.71), 0.0);
  }
}

TEST(Impulse, TriangularApexOnASampleForOddStepCounts) {
  ImpulseSpec s;
  s.shape = ImpulseShape::triangular;
  s.amplitude = 1;
  s.duration = 0.3;
  s.dt = 0.1;  // 3 steps → 4, apex at 0.15
  const TimeSeries ts = make_impulse(s);
  EXPECT_EQ(ts.size(), 5u);
  EXPECT_NEAR(ts.at(0.15), 1.0, 1e-12);
}
