// JSON for the tests, parsed by nlohmann and flattened into path → number / string / bool
// ("cracks.total", "runs[1].file").
#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace mdem::reports::test {

struct FlatJson {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;
  std::map<std::string, bool> bools;
  std::map<std::string, int> nulls;
  std::map<std::string, std::size_t> array_sizes;
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& text) : text_(text) {}
  // Throws nlohmann::json::parse_error (a std::exception) on text that is not JSON.
  FlatJson parse() const {
    FlatJson out;
    flatten("", nlohmann::json::parse(text_), out);
    return out;
  }

 private:
  static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
  static void flatten(const std::string& path, const nlohmann::json& j, FlatJson& out) {
    if (j.is_object()) {
      for (const auto& [k, v] : j.items()) flatten(join(path, k), v, out);
    } else if (j.is_array()) {
      for (std::size_t n = 0; n < j.size(); ++n) flatten(path + "[" + std::to_string(n) + "]", j[n], out);
      out.array_sizes[path] = j.size();
    } else if (j.is_string()) {
      out.strings[path] = j.get<std::string>();
    } else if (j.is_boolean()) {
      out.bools[path] = j.get<bool>();
    } else if (j.is_null()) {
      out.nulls[path] = 1;
    } else {
      out.numbers[path] = j.get<double>();
    }
  }
  std::string text_;
};

}  // namespace mdem::reports::test
