// A tiny JSON writer for summary.json: objects, arrays, escaped strings, exact doubles.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mdem::reports {

// JSON string literal body: quotes, backslashes and control characters escaped (UTF-8 kept).
std::string json_escape(std::string_view s);

// Writes indented JSON into a string. Keys go before every value inside an object; the
// writer does not check nesting beyond what it needs for commas and indentation.
class JsonWriter {
 public:
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  JsonWriter& key(std::string_view k);
  void value(double v);  // shortest form that reads back to the same double; NaN/inf → null
  void value(long long v);
  void value(unsigned long long v);
  void value(unsigned long v) { value(static_cast<unsigned long long>(v)); }
  void value(long v) { value(static_cast<long long>(v)); }
  void value(int v) { value(static_cast<long long>(v)); }
  void value(bool v);
  void value(std::string_view v);
  void value(const char* v) { value(std::string_view(v)); }
  void value(const std::string& v) { value(std::string_view(v)); }
  void value(const std::optional<double>& v);
  void null();
  const std::string& str() const { return out_; }

 private:
  void before_value();
  void newline();
  std::string out_;
  std::vector<int> counts_;  // values written at each open level
  bool after_key_ = false;
};

}  // namespace mdem::reports
