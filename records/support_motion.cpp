// Support motion for the solver: resample, baseline-correct, integrate.
#include "records/support_motion.hpp"

#include <cmath>

#include "records/baseline.hpp"
#include "records/checks.hpp"
#include "records/integrate.hpp"
#include "records/resample.hpp"

namespace mdem::records {

constexpr double max_samples = 5e7;  // 3 arrays × 8 B × 5e7 = 1.2 GB

SampledMotion prepare_support_motion(const TimeSeries& acc, double dt, bool baseline_correct) {
  require_positive(dt, "support_motion.dt");
  if (acc.t0 < 0)
    throw InputError("support_motion: expected a record starting at t >= 0, got t0 = " + format_number(acc.t0) + " s");
  SampledMotion m;
  m.dt = dt;
  if (acc.values.empty()) return m;
  const double steps = std::ceil(acc.end_time() / dt - 1e-9);
  if (steps + 1 > max_samples)
    throw InputError("support_motion.dt: " + format_number(dt) + " s over " + format_number(acc.end_time()) +
                     " s makes " + format_number(steps + 1) + " samples, expected at most " +
                     format_number(max_samples) + " (prepare at a coarser dt and interpolate with at())");

  TimeSeries grid{0.0, dt, {}, TimeSeries::AfterEnd::zero};
  if (acc.t0 == 0 && std::abs(acc.dt - dt) <= 1e-12 * dt) {
    grid.values = acc.values;  // already on the grid: no interpolation round-off
  } else {
    std::vector<double> times(std::size_t(steps) + 1);
    for (std::size_t k = 0; k < times.size(); ++k) times[k] = dt * double(k);
    TimeSeries zero_outside = acc;
    zero_outside.after_end = TimeSeries::AfterEnd::zero;  // the ground is at rest before and after
    grid.values = sample_at(zero_outside, times, Interpolation::linear);
  }
  if (baseline_correct) grid = baseline_corrected(grid);
  const VelocityDisplacement vd = integrate(grid);
  m.acc = std::move(grid.values);
  m.vel = vd.velocity.values;
  m.disp = vd.displacement.values;
  return m;
}

}  // namespace mdem::records
