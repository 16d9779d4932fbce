// Amplitude scaling of a record: by a factor, or to a target peak ground acceleration.
#pragma once
#include "records/time_series.hpp"

namespace mdem::records {

// max_k |values[k]|: the PGA when ts is an acceleration [m/s²].
double peak_abs(const TimeSeries& ts);

// Every value times factor (finite; negative flips the direction, as the user asked).
TimeSeries scaled(const TimeSeries& ts, double factor);

// Scaled so that peak_abs() equals target_pga [m/s²] > 0; InputError for an all-zero record.
TimeSeries scaled_to_pga(const TimeSeries& acc, double target_pga);

}  // namespace mdem::records
