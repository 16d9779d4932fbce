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
  std::string unit;         // the unit the file states (AT2 header line 3, "G"); empty for text files
  double unit_to_si = 0;    // that unit in m/s² (9.80665 for G); 0 when the file states none
  int first_data_line = 0;  // 1-based line of the first value, for messages about the start
};

}  // namespace mdem::records
