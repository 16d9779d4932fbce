// Lognormal fragility by maximum likelihood (Baker 2015, eq. 11) as a probit regression on ln IM.
#include "reports/fragility.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <numbers>
#include <string>

namespace mdem::reports {
namespace {

constexpr double inv_sqrt_2pi = 0.3989422804014327;

// ln Φ(η), accurate in the lower tail (where Φ underflows: the asymptotic series).
double log_cdf(double eta) {
  if (eta > -30.0) return std::log(normal_cdf(eta));
  return -0.5 * eta * eta - std::log(-eta) - 0.5 * std::log(2.0 * std::numbers::pi);
}

// φ(η)/Φ(η) (the inverse Mills ratio), also in the lower tail.
double mills(double eta) {
  if (eta > -30.0) return inv_sqrt_2pi * std::exp(-0.5 * eta * eta) / normal_cdf(eta);
  return -eta / (1.0 - 1.0 / (eta * eta));
}

struct Group {
  double t = 0.0;  // ln im − centre
  double n = 0.0, z = 0.0;
};

// Log-likelihood of η = a + b·t without the binomial constants, with its gradient and Hessian.
struct Eval {
  double ll = 0.0, ga = 0.0, gb = 0.0, haa = 0.0, hab = 0.0, hbb = 0.0;
};

Eval evaluate(const std::vector<Group>& g, double a, double b) {
  Eval e;
  for (const Group& k : g) {
    const double eta = a + b * k.t;
    const double fail = k.n - k.z;
    e.ll += k.z * log_cdf(eta) + fail * log_cdf(-eta);
    const double l1 = mills(eta), l2 = mills(-eta);
    const double d1 = k.z * l1 - fail * l2;                               // dℓ/dη
    const double d2 = -k.z * l1 * (eta + l1) - fail * l2 * (l2 - eta);    // d²ℓ/dη² <= 0
    e.ga += d1;
    e.gb += d1 * k.t;
    e.haa += d2;
    e.hab += d2 * k.t;
    e.hbb += d2 * k.t * k.t;
  }
  return e;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double normal_quantile(double p) {
  if (!(p > 0.0)) return -40.0;
  if (!(p < 1.0)) return 40.0;
  double lo = -40.0, hi = 40.0;  // bisection: 80 halvings reach double precision
  for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo)); ++k) {
    const double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double FragilityFit::probability(double im) const {
  if (!(im > 0.0) || !(theta > 0.0)) return 0.0;
  if (beta > 0.0) return normal_cdf(std::log(im / theta) / beta);
  return im > theta ? 1.0 : im < theta ? 0.0 : 0.5;
}

std::pair<double, double> FragilityFit::band(double im) const {
  const double p = probability(im);
  if (!identifiable || !(im > 0.0)) return {p, p};
  const double b = 1.0 / beta;
  const double t = std::log(im) - ln_centre;
  const double eta = b * (std::log(im / theta));
  const double var = std::max(0.0, var_a + 2.0 * t * cov_ab + t * t * var_b);
  const double half = normal_quantile(0.5 + 0.5 * confidence) * std::sqrt(var);
  return {normal_cdf(eta - half), normal_cdf(eta + half)};
}

FragilityFit fit_fragility(const std::vector<FragilityGroup>& groups, double confidence) {
  FragilityFit f;
  f.confidence = confidence;
  // Runs at the same IM are one binomial group.
  std::map<double, std::pair<int, int>> by_im;
  for (const FragilityGroup& g : groups) {
    if (!(g.im > 0.0) || !std::isfinite(g.im) || g.runs <= 0) continue;
    auto& [n, z] = by_im[g.im];
    n += g.runs;
    z += std::clamp(g.exceed, 0, g.runs);
  }
  double x_surv_max = 0.0, x_fail_min = INFINITY;
  for (const auto& [x, nz] : by_im) {
    f.runs += nz.first;
    f.exceed += nz.second;
    if (nz.second > 0) x_fail_min = std::min(x_fail_min, x);
    if (nz.first - nz.second > 0) x_surv_max = std::max(x_surv_max, x);
  }
  f.groups = static_cast<int>(by_im.size());
  auto flagged = [&](ThetaBound bound, double theta, double lo, double hi, std::string reason) {
    f.identifiable = false;
    f.bound = bound;
    f.theta = theta;
    f.theta_low = lo;
    f.theta_high = hi;
    f.beta = f.beta_low = f.beta_high = 0.0;
    f.reason = std::move(reason);
    return f;
  };
  if (by_im.empty()) return flagged(ThetaBound::between, 0.0, 0.0, 0.0, "no runs");
  const double x_min = by_im.begin()->first, x_max = by_im.rbegin()->first;
  if (f.exceed == 0)
    return flagged(ThetaBound::above, x_max, x_max, x_max,
                   "no run reached it: θ lies above the highest IM, " + fmt(x_max));
  if (f.exceed == f.runs)
    return flagged(ThetaBound::below, x_min, x_min, x_min,
                   "every run reached it: θ lies below the lowest IM, " + fmt(x_min));
  if (by_im.size() == 1)
    return flagged(ThetaBound::between, x_min, x_min, x_min,
                   "one IM only (" + fmt(x_min) + "): its fraction " + std::to_string(f.exceed) + "/" +
                       std::to_string(f.runs) + " cannot give both θ and β");
  if (x_surv_max < x_fail_min)
    return flagged(ThetaBound::between, std::sqrt(x_surv_max * x_fail_min), x_surv_max, x_fail_min,
                   "complete separation (every run at IM <= " + fmt(x_surv_max) + " stayed below, every run at " +
                       fmt(x_fail_min) + " and above reached it): β → 0, θ between the two");
  if (x_surv_max == x_fail_min)
    return flagged(ThetaBound::between, x_fail_min, x_fail_min, x_fail_min,
                   "quasi-complete separation at IM " + fmt(x_fail_min) +
                       " (below it no run reached it, above it all did): β → 0, θ at that IM");

  // Centre ln x on the runs' mean so that a and b are nearly uncorrelated.
  double centre = 0.0;
  for (const auto& [x, nz] : by_im) centre += nz.first * std::log(x);
  centre /= f.runs;
  std::vector<Group> g;
  double lnC = 0.0;
  for (const auto& [x, nz] : by_im) {
    g.push_back({std::log(x) - centre, double(nz.first), double(nz.second)});
    lnC += std::lgamma(nz.first + 1.0) - std::lgamma(nz.second + 1.0) - std::lgamma(nz.first - nz.second + 1.0);
  }
  double a = 0.0, b = 1.0;
  Eval e = evaluate(g, a, b);
  for (f.iterations = 0; f.iterations < 200; ++f.iterations) {
    // Newton step −H⁻¹g; H is negative definite (probit log-likelihood is concave).
    const double det = e.haa * e.hbb - e.hab * e.hab;
    if (!(det > 0.0)) break;
    double da = -(e.hbb * e.ga - e.hab * e.gb) / det;
    double db = -(-e.hab * e.ga + e.haa * e.gb) / det;
    Eval next;
    double step = 1.0;
    for (int half = 0; half < 60; ++half, step *= 0.5) {
      next = evaluate(g, a + step * da, b + step * db);
      if (next.ll >= e.ll - 1e-12 * std::abs(e.ll)) break;
    }
    a += step * da;
    b += step * db;
    e = next;
    if (std::abs(step * da) < 1e-12 * (1.0 + std::abs(a)) && std::abs(step * db) < 1e-12 * (1.0 + std::abs(b))) break;
  }
  const double det = e.haa * e.hbb - e.hab * e.hab;
  if (!(b > 0.0) || !(det > 0.0) || !std::isfinite(a) || !std::isfinite(b))
    return flagged(ThetaBound::between, std::sqrt(x_min * x_max), x_min, x_max,
                   "the fraction that reached it does not grow with IM: no increasing lognormal fits");
  // Covariance = inverse of the observed information −H.
  f.var_a = -e.hbb / det;
  f.var_b = -e.haa / det;
  f.cov_ab = e.hab / det;
  f.ln_centre = centre;
  f.identifiable = true;
  f.bound = ThetaBound::estimate;
  f.theta = std::exp(centre - a / b);
  f.beta = 1.0 / b;
  f.log_likelihood = e.ll + lnC;
  const double zq = normal_quantile(0.5 + 0.5 * confidence);
  // Delta method: ln θ = c − a/b, ln β = −ln b.
  const double ga = -1.0 / b, gb = a / (b * b);
  const double sd_ln_theta = std::sqrt(std::max(0.0, ga * ga * f.var_a + 2 * ga * gb * f.cov_ab + gb * gb * f.var_b));
  const double sd_ln_beta = std::sqrt(std::max(0.0, f.var_b)) / b;
  f.theta_low = f.theta * std::exp(-zq * sd_ln_theta);
  f.theta_high = f.theta * std::exp(zq * sd_ln_theta);
  f.beta_low = f.beta * std::exp(-zq * sd_ln_beta);
  f.beta_high = f.beta * std::exp(zq * sd_ln_beta);
  return f;
}

}  // namespace mdem::reports
