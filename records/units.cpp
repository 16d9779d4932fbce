// Acceleration unit names → factor to m/s².
#include "records/units.hpp"

#include <cctype>

#include "mdem/input_error.hpp"

namespace mdem::records {

double acceleration_unit(const std::string& unit) {
  // Normalise the spellings seen in record headers: case, "^2", "/s/s", "sec".
  std::string u;
  for (char c : unit)
    if (!std::isspace(static_cast<unsigned char>(c))) u += char(std::tolower(static_cast<unsigned char>(c)));
  auto replace_all = [&u](const std::string& from, const std::string& to) {
    for (std::size_t p; (p = u.find(from)) != std::string::npos;) u.replace(p, from.size(), to);
  };
  replace_all("sec", "s");
  replace_all("^2", "2");
  replace_all("/s/s", "/s2");
  replace_all("²", "2");

  if (u == "g") return standard_gravity;
  if (u == "gal" || u == "cm/s2") return 0.01;
  if (u == "m/s2") return 1.0;
  if (u == "mm/s2") return 0.001;
  throw InputError("acceleration unit: expected one of g, gal, cm/s2, m/s2, mm/s2, got \"" + unit + "\"");
}

}  // namespace mdem::records
