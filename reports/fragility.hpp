// Lognormal fragility functions P(DS >= ds | IM = x) = Φ(ln(x/θ)/β), fitted by maximum
// likelihood to grouped binomial data (Baker 2015, "Efficient analytical fragility function
// fitting using dynamic structural analysis", Earthquake Spectra 31(1), eq. 11), with a
// delta-method confidence band; data the likelihood cannot pin down come back flagged.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace mdem::reports {

// Runs at one intensity: `runs` of them, `exceed` reached the damage state.
struct FragilityGroup {
  double im = 0.0;  // > 0, in the sweep's im_unit
  int runs = 0;
  int exceed = 0;
};

// What the data say about θ when the likelihood has no finite maximum.
enum class ThetaBound {
  estimate,  // identifiable: θ is the maximum-likelihood estimate
  above,     // no run exceeded: θ lies above the highest IM (theta = that IM)
  below,     // every run exceeded: θ lies below the lowest IM (theta = that IM)
  between,   // complete separation or one IM only: θ within [theta_low, theta_high], β → 0 or unknown
};

struct FragilityFit {
  bool identifiable = false;
  std::string reason;        // why not identifiable; empty when it is
  ThetaBound bound = ThetaBound::estimate;
  double theta = 0.0;        // median [im_unit]; a bound (see `bound`) when not identifiable
  double beta = 0.0;         // dispersion of ln IM; 0 when not identifiable
  double confidence = 0.9;   // of the intervals and the band
  double theta_low = 0.0, theta_high = 0.0;  // interval of θ (delta method on ln θ), or the bounds the data give
  double beta_low = 0.0, beta_high = 0.0;    // interval of β (delta method on ln β); 0 when not identifiable
  double log_likelihood = 0.0;               // Σ ln C(n,z) + z ln p + (n−z) ln(1−p) at the estimate
  int runs = 0, exceed = 0, groups = 0, iterations = 0;
  // Covariance of (a, b) in η = a + b·(ln x − ln_centre), from the observed information
  // (probit regression: θ = exp(ln_centre − a/b), β = 1/b).
  double ln_centre = 0.0, var_a = 0.0, var_b = 0.0, cov_ab = 0.0;

  // P(DS >= ds | IM = x) of the fit; a step at θ when β is 0.
  double probability(double im) const;
  // The confidence band of P at x: Φ(η ± z·sd(η)), sd(η) from the covariance; (p, p) when not
  // identifiable.
  std::pair<double, double> band(double im) const;
};

// Maximum likelihood by Newton's method on the probit form η = a + b·(ln x − c) (concave
// log-likelihood, so Newton with step halving converges from p = ½ everywhere); θ and β follow.
// Degenerate data (no run, no exceedance, all exceed, one IM, complete or quasi-complete
// separation: the MLE of β is 0) and a fit whose P falls with IM come back identifiable=false
// with a reason, all numbers finite. Groups with im <= 0 or no runs are ignored.
FragilityFit fit_fragility(const std::vector<FragilityGroup>& groups, double confidence = 0.9);

// The standard normal CDF Φ and its inverse (the band's z for a two-sided confidence).
double normal_cdf(double z);
double normal_quantile(double p);

}  // namespace mdem::reports
