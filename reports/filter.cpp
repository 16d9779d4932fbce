// Gaussian low-pass through GSL's moving-window filters (gsl_filter.h).
#include "reports/filter.hpp"

#include <gsl/gsl_filter.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <numbers>

namespace mdem::reports {

double lowpass_sigma(double cutoff_hz) { return std::sqrt(std::log(2.0)) / (2 * std::numbers::pi * cutoff_hz); }

double lowpass_gain(double cutoff_hz, double f_hz) {
  const double s = lowpass_sigma(cutoff_hz);
  return std::exp(-2 * std::numbers::pi * std::numbers::pi * s * s * f_hz * f_hz);
}

std::vector<double> lowpass(const std::vector<double>& x, double dt, double cutoff_hz) {
  if (!(dt > 0) || !(cutoff_hz > 0) || x.size() < 3) return {};
  const double sigma = lowpass_sigma(cutoff_hz) / dt;  // samples
  if (sigma < 1) return {};
  const std::size_t half = static_cast<std::size_t>(std::ceil(4 * sigma));
  const std::size_t K = 2 * half + 1;
  // GSL's alpha is the half-window over σ: (K − 1) / (2σ).
  const double alpha = static_cast<double>(K - 1) / (2 * sigma);
  gsl_vector_const_view in = gsl_vector_const_view_array(x.data(), x.size());
  std::vector<double> y(x.size());
  gsl_vector_view out = gsl_vector_view_array(y.data(), y.size());
  gsl_filter_gaussian_workspace* w = gsl_filter_gaussian_alloc(K);
  gsl_filter_gaussian(GSL_FILTER_END_PADVALUE, alpha, 0, &in.vector, &out.vector, w);
  gsl_filter_gaussian_free(w);
  return y;
}

}  // namespace mdem::reports
