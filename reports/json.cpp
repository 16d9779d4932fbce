// to_json_text: nlohmann's escaping, std::to_chars' doubles, the layout summary.json has always had.
#include "reports/json.hpp"

#include <charconv>
#include <cmath>

namespace mdem::reports {
namespace {

std::string scalar(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

void newline(std::string& out, int depth) {
  out += '\n';
  out.append(2 * static_cast<std::size_t>(depth), ' ');
}

void write(std::string& out, const Json& j, int depth) {
  switch (j.type()) {
    case Json::value_t::object:
    case Json::value_t::array: {
      const bool object = j.is_object();
      out += object ? '{' : '[';
      bool first = true;
      for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out += ',';
        first = false;
        newline(out, depth + 1);
        if (object) out += scalar(Json(it.key())) + ": ";
        write(out, *it, depth + 1);
      }
      if (!first) newline(out, depth);
      out += object ? '}' : ']';
      return;
    }
    case Json::value_t::number_float: {
      const double v = j.get<double>();
      if (!std::isfinite(v)) {
        out += "null";
        return;
      }
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, v);
      out.append(buf, r.ptr);
      return;
    }
    default:
      out += scalar(j);  // strings, integers, booleans, null
  }
}

}  // namespace

std::string to_json_text(const Json& j) {
  std::string out;
  write(out, j, 0);
  out += '\n';
  return out;
}

}  // namespace mdem::reports
