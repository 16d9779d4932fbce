// Linear interpolation of a TimeSeries with its after-end policy.
#include "records/time_series.hpp"

#include <cmath>

namespace mdem::records {

double TimeSeries::at(double t) const {
  if (values.empty()) return 0.0;
  const bool hold = after_end == AfterEnd::hold_last;
  if (values.size() == 1) return t == t0 || hold ? values.front() : 0.0;  // a single sample has no step
  const double s = (t - t0) / dt;
  const double last = double(values.size() - 1);
  // A relative slack of 1e-12 samples keeps t == end_time() (computed in another
  // order) inside the record instead of falling to the after-end value.
  if (s < -1e-12) return hold ? values.front() : 0.0;
  if (s > last + 1e-12 * (1.0 + last)) return hold ? values.back() : 0.0;
  if (s <= 0) return values.front();
  if (s >= last) return values.back();
  const auto k = static_cast<std::size_t>(std::floor(s));
  const double f = s - double(k);
  return values[k] + f * (values[k + 1] - values[k]);
}

}  // namespace mdem::records
