// GSL 1-D interpolation behind a plain vector interface.
#include "records/interpolate.hpp"

#include <gsl/gsl_interp.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace mdem::records {

std::vector<double> interpolate(std::span<const double> x, std::span<const double> y,
                                std::span<const double> at, Interpolation method) {
  if (x.size() != y.size() || x.empty()) throw std::invalid_argument("interpolate: x and y differ in size or are empty");
  std::vector<double> out(at.size());
  if (x.size() == 1) {
    std::fill(out.begin(), out.end(), y[0]);
    return out;
  }
  // A natural spline needs 3 points; with 2 it is the straight line anyway.
  const gsl_interp_type* type =
      method == Interpolation::cubic_spline && x.size() >= 3 ? gsl_interp_cspline : gsl_interp_linear;
  std::unique_ptr<gsl_interp, decltype(&gsl_interp_free)> interp(gsl_interp_alloc(type, x.size()), gsl_interp_free);
  std::unique_ptr<gsl_interp_accel, decltype(&gsl_interp_accel_free)> acc(gsl_interp_accel_alloc(),
                                                                         gsl_interp_accel_free);
  if (!interp || !acc) throw std::bad_alloc();
  // gsl_interp_init checks monotonic x itself, but through GSL's aborting error handler.
  for (std::size_t k = 1; k < x.size(); ++k)
    if (!(x[k] > x[k - 1])) throw std::invalid_argument("interpolate: x is not strictly increasing");
  gsl_interp_init(interp.get(), x.data(), y.data(), x.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    // Clamping keeps GSL inside its domain (it would otherwise return NaN / call its handler).
    const double t = std::clamp(at[k], x.front(), x.back());
    double v = 0;
    gsl_interp_eval_e(interp.get(), x.data(), y.data(), t, acc.get(), &v);
    out[k] = v;
  }
  return out;
}

}  // namespace mdem::records
