// JSON documents of reports/ (summary.json, the calibration summary): built as
// nlohmann::ordered_json (Debian's nlohmann-json3-dev; keys stay in the order written, the
// order docs/report.md lists them), written out by to_json_text().
#pragma once
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace mdem::reports {

using Json = nlohmann::ordered_json;

// A number, or null when absent.
inline Json number_or_null(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// Two-space indent, one member per line, a final newline. Strings and keys are escaped by
// nlohmann (bytes that are not UTF-8 become U+FFFD). Doubles are written here, in the
// shortest form that reads back to the same double (std::to_chars: 3e+07, 2900000, 0.1),
// which nlohmann does not offer (it writes 30000000.0); NaN and infinities become null.
std::string to_json_text(const Json& j);

}  // namespace mdem::reports
