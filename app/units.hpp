// The unit table app/ reads quantities through: records/units.hpp, the one table, under the
// names app/ has always used (app::Dimension, app::parse_quantity, ...).
#pragma once
#include "records/units.hpp"

namespace mdem::app {

using records::Dimension;
using records::dimension_name;
using records::parse_quantity;
using records::UnitError;
using records::units_of;

}  // namespace mdem::app
