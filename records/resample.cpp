// Resampling through GSL interpolation, with the series' own after-end policy outside.
#include "records/resample.hpp"

#include <cmath>

#include "records/checks.hpp"

namespace mdem::records {

std::vector<double> sample_at(const TimeSeries& ts, std::span<const double> times, Interpolation method) {
  std::vector<double> out(times.size(), 0.0);
  if (ts.values.empty()) return out;
  std::vector<double> x(ts.values.size());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = ts.t0 + ts.dt * double(k);
  const double end = x.back();
  // Same slack as TimeSeries::at(): a time equal to the end up to round-off is inside.
  const double slack = 1e-12 * ts.dt * (1.0 + double(x.size()));
  out = interpolate(x, ts.values, times, method);
  for (std::size_t k = 0; k < times.size(); ++k)
    if (times[k] < ts.t0 - slack || times[k] > end + slack) out[k] = ts.at(times[k]);
  return out;
}

TimeSeries resampled(const TimeSeries& ts, double dt, Interpolation method) {
  require_positive(dt, "resample.dt");
  TimeSeries out{ts.t0, dt, {}, ts.after_end};
  if (ts.values.empty()) return out;
  const auto n = static_cast<std::size_t>(std::ceil((ts.end_time() - ts.t0) / dt - 1e-9));
  std::vector<double> grid(n + 1);
  for (std::size_t k = 0; k <= n; ++k) grid[k] = ts.t0 + dt * double(k);
  out.values = sample_at(ts, grid, method);
  return out;
}

}  // namespace mdem::records
