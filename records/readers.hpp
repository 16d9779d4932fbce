// Record file readers: PEER AT2, two-column text/CSV, single-column text. Output in m/s².
#pragma once
#include <string>

#include "records/record.hpp"

namespace mdem::records {

// Every reader throws mdem::InputError "file:line:column: what was expected, got what"
// for a missing or unreadable file, a garbled header, a non-numeric value, or a value
// count that does not match NPTS.

// PEER AT2: 4 header lines (title; event/station; "... UNITS OF G" or CM/S/S, CM/S^2;
// NPTS/DT as "NPTS=  4000, DT= .01000 SEC" or "7165    0.0050    NPTS, DT"), then NPTS
// values, any number per line, at t = 0, DT, 2·DT, …
Record read_peer_at2(const std::string& path);

// What to do when the time column of a two-column file is not uniformly spaced.
enum class UnevenStep {
  reject,    // InputError at the first line whose step is off (default: never guess)
  resample,  // linear interpolation onto the smallest step found (keeps every peak's timing)
};

// Which column of a text record holds the acceleration. Column 1 is always time; files of
// several components ("t, NS, EW, UD") name the one to read.
struct Column {
  int number = 0;    // 1-based, >= 2; 0: by `name`, or else column 2 of a two-column file
  std::string name;  // a field of the header line, case-insensitive ("EW", or "EW" of "EW [g]")
};

struct TextRecordOptions {
  Column column;
  UnevenStep uneven = UnevenStep::reject;
  // > 0: the rows, evenly spaced or not, are interpolated (linearly) onto t0 + k·resample_dt
  // [s] up to the last time; `uneven` is then moot. 0: the file's own step.
  double resample_dt = 0;
};

// Time and acceleration columns separated by tabs, commas, semicolons or spaces.
// Lines before the first data line whose first field is not a number are header lines
// (joined into the description); blank lines and lines starting with '#' are skipped.
// Every data line has the same number of numeric fields: 2, or as many as the first data
// line when options.column names one. The time step counts as uniform when every time
// lies on the grid t_first + k·dt, dt = (t_last − t_first)/(rows − 1), within half the last
// printed digit of the time column (times are often printed to few digits; the bound is
// kept within [1e-6, 0.25]·dt).
// to_si: factor from the file's acceleration unit to m/s² (see acceleration_unit()).
Record read_time_columns(const std::string& path, double to_si, const TextRecordOptions& options);

// read_time_columns() of a file of exactly two columns, time and acceleration.
Record read_two_column(const std::string& path, double to_si, UnevenStep uneven = UnevenStep::reject);

// One acceleration value per line, sampled at dt [s] from t = 0; header lines as above.
Record read_single_column(const std::string& path, double dt, double to_si);

}  // namespace mdem::records
