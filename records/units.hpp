// The one unit table: physical quantities in input files ("33 GPa", "980 gal") and the
// acceleration units of record headers → SI doubles. app/ reads YAML values through it,
// the record readers their headers' units.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mdem/constants.hpp"

namespace mdem::records {

using mdem::standard_gravity;  // [m/s²], the "g" of record headers and input files

enum class Dimension {
  dimensionless,  // plain number; "%" and "‰" allowed
  length,         // [m]
  time,           // [s]
  mass,           // [kg]
  density,        // [kg/m³]
  pressure,       // [Pa]
  force,          // [N]
  stiffness,      // [N/m]
  acceleration,   // [m/s²]
  velocity,       // [m/s]
  frequency,      // [Hz]
  angle,          // [rad]
  area_density,   // [kg/m²]
  energy_per_area,  // [J/m²] = [N/m]: fracture energy (the spelling N/m is a stiffness's)
};

// A value the user wrote is not a quantity of the expected dimension. The message is the
// whole complaint without a location, e.g. `expected a length with a unit, e.g. `25 mm`, got "25"`;
// the YAML reader puts file:line:column and the key in front of it.
class UnitError : public std::runtime_error {
 public:
  explicit UnitError(const std::string& what) : std::runtime_error(what) {}
};

// "a length", "a pressure", "a plain number".
std::string_view dimension_name(Dimension d);

// The unit spellings accepted for d, in the order docs/input-format.md lists them.
std::vector<std::string_view> units_of(Dimension d);

// Parses "<number>[ ]<unit>" and returns the value in SI units (angles in radians).
// A dimensioned quantity needs its unit: "25" for a length is an error, as is a unit of
// another dimension ("25 MPa" for a length). Units are case-sensitive, as in SI (mPa ≠ MPa);
// "gal"/"Gal" are both accepted. Throws UnitError.
double parse_quantity(const std::string& text, Dimension d);

// Factor to m/s² of an acceleration unit as record headers write it: the table's
// acceleration units (g, gal, cm/s2, m/s2, mm/s2) in any case, with spaces, "^2", "²",
// "/s/s" or "sec" tolerated ("CM/S/S", "cm/sec^2"). Anything else is an InputError.
double acceleration_unit(const std::string& unit);

}  // namespace mdem::records
