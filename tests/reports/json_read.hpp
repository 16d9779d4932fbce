// Minimal JSON reader for the tests: flattens a document into path → number / string / bool.
#pragma once
#include <cctype>
#include <cstdlib>
#include <map>
#include <stdexcept>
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
  explicit JsonReader(const std::string& text) : s_(text) {}
  FlatJson parse() {
    FlatJson out;
    value("", out);
    ws();
    if (p_ != s_.size()) throw std::runtime_error("json: trailing text");
    return out;
  }

 private:
  void ws() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  char peek() {
    ws();
    if (p_ >= s_.size()) throw std::runtime_error("json: unexpected end");
    return s_[p_];
  }
  void expect(char c) {
    if (peek() != c) throw std::runtime_error(std::string("json: expected ") + c + " at " + std::to_string(p_));
    ++p_;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (p_ < s_.size() && s_[p_] != '"') {
      char c = s_[p_++];
      if (c == '\\') {
        char e = s_[p_++];
        switch (e) {
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case 'r': out += '\r'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'u': out += static_cast<char>(std::stoi(s_.substr(p_, 4), nullptr, 16)); p_ += 4; break;
          default: out += e;
        }
      } else {
        out += c;
      }
    }
    expect('"');
    return out;
  }
  static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
  void value(const std::string& path, FlatJson& out) {
    const char c = peek();
    if (c == '{') {
      ++p_;
      if (peek() == '}') { ++p_; return; }
      while (true) {
        const std::string k = string();
        expect(':');
        value(join(path, k), out);
        if (peek() == ',') { ++p_; continue; }
        expect('}');
        return;
      }
    }
    if (c == '[') {
      ++p_;
      std::size_t n = 0;
      if (peek() == ']') { ++p_; out.array_sizes[path] = 0; return; }
      while (true) {
        value(path + "[" + std::to_string(n++) + "]", out);
        if (peek() == ',') { ++p_; continue; }
        expect(']');
        out.array_sizes[path] = n;
        return;
      }
    }
    if (c == '"') { out.strings[path] = string(); return; }
    if (s_.compare(p_, 4, "true") == 0) { out.bools[path] = true; p_ += 4; return; }
    if (s_.compare(p_, 5, "false") == 0) { out.bools[path] = false; p_ += 5; return; }
    if (s_.compare(p_, 4, "null") == 0) { out.nulls[path] = 1; p_ += 4; return; }
    char* end = nullptr;
    const double v = std::strtod(s_.c_str() + p_, &end);
    if (end == s_.c_str() + p_) throw std::runtime_error("json: bad value at " + std::to_string(p_));
    p_ = static_cast<std::size_t>(end - s_.c_str());
    out.numbers[path] = v;
  }
  std::string s_;
  std::size_t p_ = 0;
};

}  // namespace mdem::reports::test
