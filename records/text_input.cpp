// Reading lines and numeric fields for the record parsers.
#include "records/text_input.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>

// GCC 12 reports a false -Wrestrict inside input_location()'s `":" + std::to_string()`
// once inlined here (GCC bug 105651); the code is correct.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "mdem/input_error.hpp"

namespace mdem::records::text {

std::vector<std::string> read_lines(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(input_location(path, 0, 0, "") + "expected a record file, got a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(input_location(path, 0, 0, "") + "cannot open the record file (" +
                     (err ? std::strerror(err) : "unreadable") + ")");
  }
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(input_location(path, 0, 0, "") + "cannot read the record file");
  std::string_view rest = bytes;
  // A UTF-8 byte order mark (Windows editors, Excel's "CSV UTF-8") is not part of the first
  // line: left there it hides the first number, and a data row would pass for a header.
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);
  if (rest.starts_with("\xFF\xFE") || rest.starts_with("\xFE\xFF"))
    throw InputError(input_location(path, 1, 1, "") +
                     "expected a text file in ASCII or UTF-8, got UTF-16 (its byte order mark); save it as UTF-8");
  // Line ends as agencies write them: LF, CR LF, CR CR LF (a CR LF file passed once more
  // through a text-mode copy) and a lone CR (old Mac): any run of CRs before an LF is one end.
  std::vector<std::string> lines;
  std::size_t i = 0;
  const std::size_t n = rest.size();
  while (i < n) {
    const std::size_t e = rest.find_first_of("\r\n", i);
    if (e == std::string_view::npos) {
      lines.emplace_back(rest.substr(i));
      break;
    }
    lines.emplace_back(rest.substr(i, e - i));
    std::size_t j = e;
    while (j < n && rest[j] == '\r') ++j;
    i = j < n && rest[j] == '\n' ? j + 1 : e + 1;  // CRs then LF: one end; a CR alone: one end
  }
  return lines;
}

std::vector<Field> split_fields(std::string_view line) {
  auto is_sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\v' || c == '\f'; };
  std::vector<Field> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_sep(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_sep(line[i])) ++i;
    if (i > start) out.push_back({line.substr(start, i - start), int(start) + 1});
  }
  return out;
}

std::optional<double> parse_number(std::string_view f) {
  if (f.empty()) return std::nullopt;
  std::string s(f);
  if (s.front() == '+') s.erase(0, 1);  // from_chars refuses a leading '+'
  for (char& c : s)
    if (c == 'D' || c == 'd') c = 'E';
  if (s.empty() || s.front() == '+') return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string quote(std::string_view f) {
  std::string s(f.substr(0, 40));
  if (f.size() > 40) s += "...";
  return "\"" + s + "\"";
}

void fail(const std::string& path, int line, int column, const std::string& what) {
  throw InputError(input_location(path, line, column, "") + what);
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

}  // namespace mdem::records::text
