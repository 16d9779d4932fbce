// Record scaling.
#include "records/scaling.hpp"

#include <cmath>

#include "records/checks.hpp"

namespace mdem::records {

double peak_abs(const TimeSeries& ts) {
  double p = 0;
  for (double v : ts.values) p = std::max(p, std::abs(v));
  return p;
}

TimeSeries scaled(const TimeSeries& ts, double factor) {
  require_finite(factor, "scale");
  TimeSeries out = ts;
  for (double& v : out.values) v *= factor;
  return out;
}

TimeSeries scaled_to_pga(const TimeSeries& acc, double target_pga) {
  require_positive(target_pga, "scale_to_pga");
  const double pga = peak_abs(acc);
  if (!(pga > 0)) throw InputError("scale_to_pga: expected a record with a non-zero peak, got all zeros");
  return scaled(acc, target_pga / pga);
}

}  // namespace mdem::records
