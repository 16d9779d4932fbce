// Acceleration units accepted in input files, converted to m/s² at the parser.
#pragma once
#include <string>

#include "mdem/constants.hpp"

namespace mdem::records {

using mdem::standard_gravity;  // [m/s²], the "g" of record headers

// Factor to m/s² for "g", "gal" (= cm/s²), "cm/s2", "m/s2", "mm/s2". Case and the
// spellings "cm/s^2", "m/s/s", "cm/sec2" are tolerated; anything else is an InputError.
double acceleration_unit(const std::string& unit);

}  // namespace mdem::records
