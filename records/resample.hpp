// Resampling a TimeSeries onto another uniform step.
#pragma once
#include <span>
#include <vector>

#include "records/interpolate.hpp"
#include "records/time_series.hpp"

namespace mdem::records {

// ts at each of `times`: interpolated inside [t0, end_time()] (GSL, `method`), and by
// ts.after_end outside it, exactly as ts.at() would for the linear method.
std::vector<double> sample_at(const TimeSeries& ts, std::span<const double> times,
                              Interpolation method = Interpolation::linear);

// ts on t0 + k·dt, k = 0 … ceil((end − t0)/dt): the grid covers the whole record, and a
// last point past the end takes the after-end value. Coarsening does not filter: peaks
// between the new samples are lost (choose dt ≤ the record's step for support motion).
TimeSeries resampled(const TimeSeries& ts, double dt, Interpolation method = Interpolation::linear);

}  // namespace mdem::records
