// A ground-motion record as read from a file: the acceleration and where it came from.
#pragma once
#include <cstddef>
#include <string>

#include "records/time_series.hpp"

namespace mdem::records {

struct Record {
  TimeSeries acceleration;  // [m/s²], after_end = zero
  std::string description;  // event / station line of the header, or the file name
  std::size_t npts = 0;     // number of samples (header NPTS, or data rows)
  double dt = 0;            // sampling step [s], equal to acceleration.dt
};

}  // namespace mdem::records
