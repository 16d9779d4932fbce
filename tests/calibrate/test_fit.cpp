// The NLopt wrapper on objectives with a known minimum (MercuryDPM's identity test).
#include <gtest/gtest.h>

#include <cmath>

#include "calibrate/fit.hpp"

namespace mc = mdem::calibrate;

TEST(Fit, IdentityObjectiveRecoversTheMinimum) {
  // (x − 0.3)² + 4(y + 1.2)²: BOBYQA's quadratic model is exact, so the minimum is found to
  // the x tolerance (1e-6 relative here) in a few dozen evaluations.
  const mc::Objective f = [](const std::vector<double>& x, bool*) {
    return (x[0] - 0.3) * (x[0] - 0.3) + 4.0 * (x[1] + 1.2) * (x[1] + 1.2);
  };
  mc::FitOptions o;
  o.x_tolerance = 1e-6;
  o.max_evaluations = 200;
  for (const char* algorithm : {"LN_BOBYQA", "LN_SBPLX"}) {
    o.algorithm = algorithm;
    const mc::FitResult r = mc::fit(f, {1.0, 1.0}, {{-2.0, -2.0}, {2.0, 2.0}}, o);
    EXPECT_NEAR(r.x[0], 0.3, 1e-4) << algorithm;
    EXPECT_NEAR(r.x[1], -1.2, 1e-4) << algorithm;
    EXPECT_LT(r.evaluations, 200) << algorithm;
  }
}

TEST(Fit, OneDimensionAndBoundsHold) {
  // Minimum outside the box: the answer is the bound.
  const mc::Objective f = [](const std::vector<double>& x, bool*) { return (x[0] - 5.0) * (x[0] - 5.0); };
  mc::FitOptions o;
  const mc::FitResult r = mc::fit(f, {0.0}, {{-1.0}, {1.0}}, o);
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
}

TEST(Fit, ObjectiveCanStopTheSearch) {
  int calls = 0;
  const mc::Objective f = [&](const std::vector<double>& x, bool* stop) {
    ++calls;
    if (calls == 3) *stop = true;
    return x[0] * x[0];
  };
  const mc::FitResult r = mc::fit(f, {0.5}, {{-1.0}, {1.0}}, {});
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(r.evaluations, 3);
  EXPECT_EQ(r.stop_reason, "targets met");
}

TEST(Fit, RejectsUnknownAlgorithmAndBadBounds) {
  const mc::Objective f = [](const std::vector<double>& x, bool*) { return x[0]; };
  mc::FitOptions o;
  o.algorithm = "LN_NOPE";
  EXPECT_THROW(mc::fit(f, {0.0}, {{-1.0}, {1.0}}, o), std::invalid_argument);
  EXPECT_THROW(mc::fit(f, {0.0}, {{1.0}, {-1.0}}, {}), std::invalid_argument);
}
