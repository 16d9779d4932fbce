// The lognormal fragility fit (reports/fragility.hpp) recovers θ and β of data drawn from a
// known lognormal, says so when the data cannot give them, and its band narrows with more runs.
#include "reports/fragility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

namespace mdem::reports {
namespace {

// Ten levels from 0.1 to 1.0 g: below θ = 0.4 g the fraction is near 0, above it near 1.
std::vector<double> levels() {
  std::vector<double> x;
  for (int k = 1; k <= 10; ++k) x.push_back(0.1 * k);
  return x;
}

// z_j = round(n·Φ(ln(x_j/θ)/β)): the expected counts.
std::vector<FragilityGroup> expected_counts(double theta, double beta, int n) {
  std::vector<FragilityGroup> g;
  for (double x : levels())
    g.push_back({x, n, static_cast<int>(std::lround(n * normal_cdf(std::log(x / theta) / beta)))});
  return g;
}

// A binomial sample with a fixed seed. The uniform numbers come from mt19937_64's raw output
// (fixed by the standard), not from a distribution whose algorithm the library chooses.
std::vector<FragilityGroup> binomial_sample(double theta, double beta, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<FragilityGroup> g;
  for (double x : levels()) {
    const double p = normal_cdf(std::log(x / theta) / beta);
    int z = 0;
    for (int k = 0; k < n; ++k) z += static_cast<double>(rng() >> 11) * 0x1p-53 < p ? 1 : 0;
    g.push_back({x, n, z});
  }
  return g;
}

void expect_finite(const FragilityFit& f) {
  for (double v : {f.theta, f.beta, f.theta_low, f.theta_high, f.beta_low, f.beta_high, f.log_likelihood})
    EXPECT_TRUE(std::isfinite(v)) << f.reason;
  for (double x : {0.05, 0.4, 2.0}) {
    EXPECT_TRUE(std::isfinite(f.probability(x)));
    const auto [lo, hi] = f.band(x);
    EXPECT_TRUE(std::isfinite(lo) && std::isfinite(hi));
  }
}

TEST(Fragility, NormalQuantileInvertsTheCdf) {
  EXPECT_NEAR(normal_quantile(0.95), 1.6448536269514722, 1e-12);
  EXPECT_NEAR(normal_cdf(normal_quantile(0.16)), 0.16, 1e-14);
}

TEST(Fragility, RecoversThetaAndBetaFromExpectedCounts) {
  for (const double beta : {0.35, 0.6}) {
    const FragilityFit f = fit_fragility(expected_counts(0.4, beta, 400));
    ASSERT_TRUE(f.identifiable) << f.reason;
    EXPECT_EQ(f.runs, 4000);
    // Counts rounded to whole runs move θ and β by well under 1 %; 5 % is the bar.
    EXPECT_NEAR(f.theta, 0.4, 0.05 * 0.4) << "beta " << beta;
    EXPECT_NEAR(f.beta, beta, 0.05 * beta);
    EXPECT_NEAR(f.theta, 0.4, 0.01 * 0.4);
    EXPECT_NEAR(f.beta, beta, 0.01 * beta);
    EXPECT_LT(f.theta_low, f.theta);
    EXPECT_GT(f.theta_high, f.theta);
    EXPECT_LT(f.beta_low, f.beta);
    EXPECT_GT(f.beta_high, f.beta);
  }
}

TEST(Fragility, RecoversThetaAndBetaFromARandomSample) {
  for (const double beta : {0.35, 0.6}) {
    // 2000 runs per level: the standard error of β is ~2 % (0.6) and of θ ~1 %, so 5 % is
    // more than two standard errors; the seed is fixed, so the test is deterministic.
    const FragilityFit f = fit_fragility(binomial_sample(0.4, beta, 2000, 18));
    ASSERT_TRUE(f.identifiable) << f.reason;
    EXPECT_NEAR(f.theta, 0.4, 0.05 * 0.4) << "beta " << beta;
    EXPECT_NEAR(f.beta, beta, 0.05 * beta);
    std::printf("random sample, beta %g: theta %.4f [%.4f, %.4f], beta %.4f [%.4f, %.4f]\n", beta, f.theta,
                f.theta_low, f.theta_high, f.beta, f.beta_low, f.beta_high);
    // The error is within three standard errors of the delta method (a 90 % interval misses
    // one time in ten, as it should: 400 samples of 10 × 100 runs cover 0.89–0.905).
    const double sd_ln_theta = std::log(f.theta_high / f.theta) / normal_quantile(0.95);
    EXPECT_LT(std::abs(std::log(f.theta / 0.4)), 3 * sd_ln_theta);
    const double sd_ln_beta = std::log(f.beta_high / f.beta) / normal_quantile(0.95);
    EXPECT_LT(std::abs(std::log(f.beta / beta)), 3 * sd_ln_beta);
    EXPECT_LT(sd_ln_theta, 0.02);  // the sample is large enough for the 5 % bar above
  }
}

TEST(Fragility, MaximisesTheBinomialLikelihood) {
  const std::vector<FragilityGroup> g = binomial_sample(0.5, 0.45, 30, 5);
  const FragilityFit f = fit_fragility(g);
  ASSERT_TRUE(f.identifiable) << f.reason;
  auto ll = [&](double theta, double beta) {
    double s = 0;
    for (const FragilityGroup& k : g) {
      const double p = normal_cdf(std::log(k.im / theta) / beta);
      s += std::lgamma(k.runs + 1.0) - std::lgamma(k.exceed + 1.0) - std::lgamma(k.runs - k.exceed + 1.0);
      s += k.exceed * std::log(p) + (k.runs - k.exceed) * std::log1p(-p);
    }
    return s;
  };
  EXPECT_NEAR(f.log_likelihood, ll(f.theta, f.beta), 1e-9 * std::abs(f.log_likelihood));
  for (double dt : {-0.01, 0.01})
    for (double db : {-0.01, 0.0, 0.01}) EXPECT_LT(ll(f.theta * (1 + dt), f.beta * (1 + db)), f.log_likelihood);
}

TEST(Fragility, EveryRunOrNoRunExceedingIsFlagged) {
  std::vector<FragilityGroup> all, none;
  for (double x : levels()) {
    all.push_back({x, 5, 5});
    none.push_back({x, 5, 0});
  }
  const FragilityFit a = fit_fragility(all);
  EXPECT_FALSE(a.identifiable);
  EXPECT_EQ(a.bound, ThetaBound::below);
  EXPECT_DOUBLE_EQ(a.theta, 0.1);
  EXPECT_NE(a.reason.find("every run"), std::string::npos);
  expect_finite(a);
  const FragilityFit n = fit_fragility(none);
  EXPECT_FALSE(n.identifiable);
  EXPECT_EQ(n.bound, ThetaBound::above);
  EXPECT_DOUBLE_EQ(n.theta, 1.0);
  EXPECT_NE(n.reason.find("no run"), std::string::npos);
  expect_finite(n);
}

TEST(Fragility, CompleteSeparationIsFlaggedWithThetaBetweenTheLevels) {
  std::vector<FragilityGroup> g;
  for (double x : levels()) g.push_back({x, 4, x < 0.45 ? 0 : 4});
  const FragilityFit f = fit_fragility(g);
  EXPECT_FALSE(f.identifiable);
  EXPECT_EQ(f.bound, ThetaBound::between);
  EXPECT_DOUBLE_EQ(f.theta_low, 0.4);
  EXPECT_DOUBLE_EQ(f.theta_high, 0.5);
  EXPECT_GT(f.theta, 0.4);
  EXPECT_LT(f.theta, 0.5);
  EXPECT_EQ(f.beta, 0.0);
  EXPECT_NE(f.reason.find("complete separation"), std::string::npos);
  expect_finite(f);
  // A mixed level with none below and all above: quasi-complete, θ at that level.
  g[4].exceed = 2;  // x = 0.5
  const FragilityFit q = fit_fragility(g);
  EXPECT_FALSE(q.identifiable);
  EXPECT_DOUBLE_EQ(q.theta, 0.5);
  EXPECT_NE(q.reason.find("quasi-complete"), std::string::npos);
  expect_finite(q);
  // One run on the other side of the cut overlaps the data: the fit is identifiable.
  g[2].exceed = 1;  // x = 0.3
  EXPECT_TRUE(fit_fragility(g).identifiable);
}

TEST(Fragility, OneLevelOnlyAndNoRunsAreFlagged) {
  const FragilityFit one = fit_fragility({{0.3, 10, 4}, {0.3, 10, 3}});
  EXPECT_FALSE(one.identifiable);
  EXPECT_EQ(one.runs, 20);
  EXPECT_EQ(one.exceed, 7);
  EXPECT_DOUBLE_EQ(one.theta, 0.3);
  EXPECT_NE(one.reason.find("one IM only"), std::string::npos);
  expect_finite(one);
  const FragilityFit empty = fit_fragility({{0.0, 3, 1}, {0.2, 0, 0}});
  EXPECT_FALSE(empty.identifiable);
  EXPECT_EQ(empty.reason, "no runs");
  expect_finite(empty);
}

TEST(Fragility, FallingFractionIsFlagged) {
  std::vector<FragilityGroup> g;
  for (double x : levels()) g.push_back({x, 20, static_cast<int>(std::lround(20 * (1.0 - normal_cdf(std::log(x / 0.4) / 0.4))))});
  const FragilityFit f = fit_fragility(g);
  EXPECT_FALSE(f.identifiable);
  EXPECT_NE(f.reason.find("does not grow"), std::string::npos);
  expect_finite(f);
}

TEST(Fragility, BandHoldsTheCurveAndNarrowsWithMoreRuns) {
  const FragilityFit few = fit_fragility(expected_counts(0.4, 0.35, 40));
  const FragilityFit many = fit_fragility(expected_counts(0.4, 0.35, 640));
  ASSERT_TRUE(few.identifiable && many.identifiable);
  for (double x : {0.15, 0.3, 0.4, 0.55, 0.8}) {
    for (const FragilityFit* f : {&few, &many}) {
      const auto [lo, hi] = f->band(x);
      EXPECT_LT(lo, f->probability(x)) << x;
      EXPECT_GT(hi, f->probability(x)) << x;
    }
    // 16 times the runs: the delta-method band is 1/√16 as wide (to within the rounding of
    // the counts and the curvature of Φ).
    const double w_few = few.band(x).second - few.band(x).first;
    const double w_many = many.band(x).second - many.band(x).first;
    EXPECT_NEAR(w_many / w_few, 0.25, 0.05) << x;
  }
  EXPECT_LT(many.theta_high - many.theta_low, 0.3 * (few.theta_high - few.theta_low));
}

}  // namespace
}  // namespace mdem::reports
