// Velocity-polynomial baseline correction: constrained least squares via GSL LU.
#include "records/baseline.hpp"

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <memory>
#include <string>

#include "records/checks.hpp"
#include "records/integrate.hpp"

namespace mdem::records {

TimeSeries baseline_corrected(const TimeSeries& acc, const BaselineOptions& o) {
  if (o.order < 1 || o.order > 6)
    throw InputError("baseline.order: expected a whole number from 1 to 6, got " + std::to_string(o.order));
  if (o.zero_final_displacement && o.order < 2)
    throw InputError("baseline.order: expected 2 or more to also zero the final displacement, got 1");
  const std::size_t n = acc.values.size();
  // With fewer samples than coefficients + 2 the fit is not determined (and GSL's LU
  // solve would abort through its error handler on the singular system).
  if (n < std::size_t(o.order) + 2)
    throw InputError("baseline: expected at least " + std::to_string(o.order + 2) + " samples for order " +
                     std::to_string(o.order) + ", got " + std::to_string(n));
  const VelocityDisplacement vd = integrate(acc);
  const double duration = acc.end_time() - acc.t0;
  const std::size_t m = std::size_t(o.order);             // coefficients c_1 … c_m
  const std::size_t q = o.zero_final_displacement ? 2 : 1;  // constraints

  // KKT system [XᵀX Cᵀ; C 0] [c; λ] = [Xᵀv; b], X_ik = τ_i^k.
  using Matrix = std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)>;
  using Vector = std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)>;
  const std::size_t size = m + q;
  Matrix K(gsl_matrix_calloc(size, size), gsl_matrix_free);
  Vector rhs(gsl_vector_calloc(size), gsl_vector_free), sol(gsl_vector_alloc(size), gsl_vector_free);
  std::vector<double> powers(m);
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = double(i) / double(n - 1);
    double p = 1;
    for (std::size_t k = 0; k < m; ++k) powers[k] = (p *= tau);
    for (std::size_t a = 0; a < m; ++a) {
      *gsl_vector_ptr(rhs.get(), a) += powers[a] * vd.velocity.values[i];
      for (std::size_t b = 0; b < m; ++b) *gsl_matrix_ptr(K.get(), a, b) += powers[a] * powers[b];
    }
  }
  for (std::size_t k = 0; k < m; ++k) {
    // p(1) = Σ c_k;  ∫₀¹ p dτ = Σ c_k/(k+1) with the exponent k+1 of column k.
    gsl_matrix_set(K.get(), m, k, 1.0);
    gsl_matrix_set(K.get(), k, m, 1.0);
    if (q == 2) {
      gsl_matrix_set(K.get(), m + 1, k, 1.0 / double(k + 2));
      gsl_matrix_set(K.get(), k, m + 1, 1.0 / double(k + 2));
    }
  }
  gsl_vector_set(rhs.get(), m, vd.velocity.values.back());
  if (q == 2) gsl_vector_set(rhs.get(), m + 1, vd.displacement.values.back() / duration);

  std::unique_ptr<gsl_permutation, decltype(&gsl_permutation_free)> perm(gsl_permutation_alloc(size),
                                                                         gsl_permutation_free);
  int sign = 0;
  gsl_linalg_LU_decomp(K.get(), perm.get(), &sign);
  gsl_linalg_LU_solve(K.get(), perm.get(), rhs.get(), sol.get());

  TimeSeries out = acc;
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = double(i) / double(n - 1);
    double dp = 0, p = 1;  // dp/dτ = Σ k c_k τ^(k−1)
    for (std::size_t k = 0; k < m; ++k) {
      dp += double(k + 1) * gsl_vector_get(sol.get(), k) * p;
      p *= tau;
    }
    out.values[i] -= dp / duration;
  }
  return out;
}

}  // namespace mdem::records
