// The unit table app/ reads quantities through: records/units.hpp, the one table, under the
// names app/ has always used (app::Dimension, app::parse_quantity, ...).
#pragma once
#include <string>

#include "records/units.hpp"

namespace mdem::app {

using records::Dimension;
using records::dimension_name;
using records::parse_quantity;
using records::UnitError;
using records::units_of;

// A wall time as the CLI's cadence flags take it (--checkpoint-every, --progress-every): a time
// quantity of the unit table ("30s", "10 min", "1h"), "sec" also read as "s". Throws UnitError.
inline double wall_seconds(std::string text) {
  if (text.size() > 3 && text.compare(text.size() - 3, 3, "sec") == 0) text.replace(text.size() - 3, 3, "s");
  return parse_quantity(text, Dimension::time);
}

}  // namespace mdem::app
