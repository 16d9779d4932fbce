// Running integrals of piecewise-linear signals.
#include "records/integrate.hpp"

namespace mdem::records {

TimeSeries cumulative_trapezoid(const TimeSeries& ts, double initial) {
  TimeSeries out{ts.t0, ts.dt, std::vector<double>(ts.values.size()), TimeSeries::AfterEnd::hold_last};
  if (ts.values.empty()) return out;
  out.values[0] = initial;
  for (std::size_t k = 1; k < ts.values.size(); ++k)
    out.values[k] = out.values[k - 1] + 0.5 * ts.dt * (ts.values[k - 1] + ts.values[k]);
  return out;
}

VelocityDisplacement integrate(const TimeSeries& acc) {
  VelocityDisplacement r{cumulative_trapezoid(acc), {acc.t0, acc.dt, {}, TimeSeries::AfterEnd::hold_last}};
  const auto& a = acc.values;
  const auto& v = r.velocity.values;
  auto& d = r.displacement.values;
  d.assign(a.size(), 0.0);
  const double h = acc.dt;
  for (std::size_t k = 1; k < a.size(); ++k)
    d[k] = d[k - 1] + h * v[k - 1] + h * h * (2 * a[k - 1] + a[k]) / 6;
  return r;
}

}  // namespace mdem::records
