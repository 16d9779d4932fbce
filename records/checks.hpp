// Argument checks shared by records/: what a user can get wrong becomes an InputError.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

#include "mdem/input_error.hpp"

namespace mdem::records {

// %.10g: enough digits to show why a value was refused (1e-9 is not 0.000000).
inline std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// key is the name a scenario would use ("sine.period"); the app adds the file position.
inline void require_positive(double v, const std::string& key) {
  if (!(std::isfinite(v) && v > 0))
    throw InputError(key + ": expected a positive number, got " + format_number(v));
}

inline void require_non_negative(double v, const std::string& key) {
  if (!(std::isfinite(v) && v >= 0))
    throw InputError(key + ": expected a number >= 0, got " + format_number(v));
}

inline void require_finite(double v, const std::string& key) {
  if (!std::isfinite(v)) throw InputError(key + ": expected a finite number, got " + format_number(v));
}

}  // namespace mdem::records
