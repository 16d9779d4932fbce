// Acceleration units accepted in input files, converted to m/s² at the parser.
#pragma once
#include <string>

namespace mdem::records {

inline constexpr double standard_gravity = 9.80665;  // [m/s²], the "g" of record headers

// Factor to m/s² for "g", "gal" (= cm/s²), "cm/s2", "m/s2", "mm/s2". Case and the
// spellings "cm/s^2", "m/s/s", "cm/sec2" are tolerated; anything else is an InputError.
double acceleration_unit(const std::string& unit);

}  // namespace mdem::records
