// The unit table behind parse_quantity() and acceleration_unit(); see docs/input-format.md#units.
#include "records/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

#include "mdem/constants.hpp"
#include "mdem/input_error.hpp"

namespace mdem::records {
namespace {

// value_SI = value · mul / div. Design note: decimal prefixes are divisions (25 mm = 25/1000 m)
// rather than multiplications by an inexact 0.001, so the SI value is the correctly rounded one.
struct Unit {
  std::string_view name;
  Dimension dim;
  double mul;
  double div;
};

// One spelling per unit; "^2", "²", "^3", "³", "µ" and "°" are normalised before lookup.
// Spellings are unique across dimensions, which is why "g" is standard gravity and there is no gram.
constexpr double pi = std::numbers::pi;
constexpr double psi = 0.45359237 * standard_gravity / (0.0254 * 0.0254);  // lbf/in², exactly by definition
constexpr std::array kUnits{
    Unit{"%", Dimension::dimensionless, 1, 100},
    Unit{"‰", Dimension::dimensionless, 1, 1000},
    Unit{"m", Dimension::length, 1, 1},
    Unit{"cm", Dimension::length, 1, 100},
    Unit{"mm", Dimension::length, 1, 1000},
    Unit{"um", Dimension::length, 1, 1e6},
    Unit{"km", Dimension::length, 1000, 1},
    Unit{"s", Dimension::time, 1, 1},
    Unit{"ms", Dimension::time, 1, 1000},
    Unit{"us", Dimension::time, 1, 1e6},
    Unit{"min", Dimension::time, 60, 1},
    Unit{"h", Dimension::time, 3600, 1},
    Unit{"kg", Dimension::mass, 1, 1},
    Unit{"kg/m3", Dimension::density, 1, 1},
    Unit{"g/cm3", Dimension::density, 1000, 1},
    Unit{"Pa", Dimension::pressure, 1, 1},
    Unit{"kPa", Dimension::pressure, 1e3, 1},
    Unit{"MPa", Dimension::pressure, 1e6, 1},
    Unit{"GPa", Dimension::pressure, 1e9, 1},
    Unit{"N/m2", Dimension::pressure, 1, 1},
    Unit{"kN/m2", Dimension::pressure, 1e3, 1},
    Unit{"N/mm2", Dimension::pressure, 1e6, 1},
    Unit{"psi", Dimension::pressure, psi, 1},
    Unit{"ksi", Dimension::pressure, psi * 1000, 1},
    Unit{"N", Dimension::force, 1, 1},
    Unit{"kN", Dimension::force, 1e3, 1},
    Unit{"MN", Dimension::force, 1e6, 1},
    Unit{"N/m", Dimension::stiffness, 1, 1},
    Unit{"kN/m", Dimension::stiffness, 1e3, 1},
    Unit{"MN/m", Dimension::stiffness, 1e6, 1},
    Unit{"GN/m", Dimension::stiffness, 1e9, 1},
    Unit{"N/mm", Dimension::stiffness, 1e3, 1},
    Unit{"kN/mm", Dimension::stiffness, 1e6, 1},
    Unit{"m/s2", Dimension::acceleration, 1, 1},
    Unit{"cm/s2", Dimension::acceleration, 1, 100},
    Unit{"mm/s2", Dimension::acceleration, 1, 1000},
    Unit{"gal", Dimension::acceleration, 1, 100},
    Unit{"Gal", Dimension::acceleration, 1, 100},
    Unit{"g", Dimension::acceleration, standard_gravity, 1},
    Unit{"m/s", Dimension::velocity, 1, 1},
    Unit{"cm/s", Dimension::velocity, 1, 100},
    Unit{"mm/s", Dimension::velocity, 1, 1000},
    Unit{"km/s", Dimension::velocity, 1000, 1},
    Unit{"Hz", Dimension::frequency, 1, 1},
    Unit{"kHz", Dimension::frequency, 1000, 1},
    Unit{"rad", Dimension::angle, 1, 1},
    Unit{"deg", Dimension::angle, pi, 180},
    Unit{"kg/m2", Dimension::area_density, 1, 1},
    Unit{"J/m2", Dimension::energy_per_area, 1, 1},
    Unit{"kJ/m2", Dimension::energy_per_area, 1000, 1},
};

std::string_view example(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "0.2";
    case Dimension::length: return "25 mm";
    case Dimension::time: return "0.2 s";
    case Dimension::mass: return "1.5 kg";
    case Dimension::density: return "2400 kg/m3";
    case Dimension::pressure: return "30 MPa";
    case Dimension::force: return "10 kN";
    case Dimension::stiffness: return "1e9 N/m";
    case Dimension::acceleration: return "9.81 m/s2";
    case Dimension::velocity: return "0.5 m/s";
    case Dimension::frequency: return "2 Hz";
    case Dimension::angle: return "30 deg";
    case Dimension::area_density: return "240 kg/m2";
    case Dimension::energy_per_area: return "140 J/m2";
  }
  return "";
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::string normalise(std::string_view unit) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 6> spellings{{
      {"^2", "2"}, {"²", "2"}, {"^3", "3"}, {"³", "3"}, {"µ", "u"}, {"°", "deg"}}};
  std::string s(unit);
  for (const auto& [from, to] : spellings) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

const Unit* find_unit(std::string_view name) {
  for (const Unit& u : kUnits) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

std::string expected(Dimension d) {
  if (d == Dimension::dimensionless) return "expected a plain number";
  std::string s = "expected " + std::string(dimension_name(d)) + " (";
  const auto names = units_of(d);
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + std::string(names[i]);
  return s + ")";
}

std::string got(const std::string& text) { return "got \"" + text + "\""; }

}  // namespace

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "a plain number";
    case Dimension::length: return "a length";
    case Dimension::time: return "a time";
    case Dimension::mass: return "a mass";
    case Dimension::density: return "a density";
    case Dimension::pressure: return "a pressure";
    case Dimension::force: return "a force";
    case Dimension::stiffness: return "a stiffness";
    case Dimension::acceleration: return "an acceleration";
    case Dimension::velocity: return "a velocity";
    case Dimension::frequency: return "a frequency";
    case Dimension::angle: return "an angle";
    case Dimension::area_density: return "a mass per area";
    case Dimension::energy_per_area: return "an energy per area";
  }
  return "a quantity";
}

std::vector<std::string_view> units_of(Dimension d) {
  std::vector<std::string_view> names;
  for (const Unit& u : kUnits) {
    if (u.dim == d) names.push_back(u.name);
  }
  return names;
}

double parse_quantity(const std::string& text, Dimension d) {
  std::string_view s = trim(text);
  // from_chars takes no leading '+'; accept exactly one.
  if (s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-') s.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || !std::isfinite(value)) {
    if (d == Dimension::dimensionless) throw UnitError(expected(d) + ", " + got(text));
    throw UnitError("expected " + std::string(dimension_name(d)) + " like `" + std::string(example(d)) + "`, " +
                    got(text));
  }
  const std::string_view written = trim(std::string_view(end, s.data() + s.size() - end));
  if (written.empty()) {
    if (d == Dimension::dimensionless) return value;
    throw UnitError("expected " + std::string(dimension_name(d)) + " with a unit, e.g. `" + std::string(example(d)) +
                    "`, " + got(text));
  }
  const std::string name = normalise(written);
  if (const Unit* u = find_unit(name)) {
    if (u->dim == d) return value * u->mul / u->div;
    throw UnitError(expected(d) + ", " + got(text) + ", which is " + std::string(dimension_name(u->dim)));
  }
  std::string message = expected(d) + ", " + got(text) + ": unknown unit `" + std::string(written) + "`";
  for (std::string_view candidate : units_of(d)) {
    if (equal_ignoring_case(candidate, name)) {
      message += "; did you mean `" + std::string(candidate) + "`?";
      break;
    }
  }
  throw UnitError(message);
}

double acceleration_unit(const std::string& unit) {
  // The spellings seen in record headers: any case, spaces, "sec", "^2", "²", "/s/s".
  std::string u;
  for (char c : unit)
    if (!std::isspace(static_cast<unsigned char>(c))) u += char(std::tolower(static_cast<unsigned char>(c)));
  auto replace_all = [&u](const std::string& from, const std::string& to) {
    for (std::size_t p; (p = u.find(from)) != std::string::npos;) u.replace(p, from.size(), to);
  };
  replace_all("sec", "s");
  replace_all("/s/s", "/s2");
  u = normalise(u);
  std::string known;
  for (const Unit& k : kUnits) {
    if (k.dim != Dimension::acceleration) continue;
    if (equal_ignoring_case(k.name, u)) return k.mul / k.div;
    if (k.name != "Gal") known += (known.empty() ? "" : ", ") + std::string(k.name);
  }
  throw InputError("acceleration unit: expected one of " + known + ", got \"" + unit + "\"");
}

}  // namespace mdem::records
