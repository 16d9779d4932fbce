// Line and field reading shared by the record parsers, keeping 1-based line/column for errors.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mdem::records::text {

struct Field {
  std::string_view text;
  int column = 0;  // 1-based byte column of the field's first character
};

// Whole file as lines without their line ends (LF, CR LF, CR CR LF or a lone CR) and without
// a leading UTF-8 byte order mark; InputError if it cannot be read or is UTF-16.
std::vector<std::string> read_lines(const std::string& path);

// Fields separated by runs of spaces, tabs, commas or semicolons.
std::vector<Field> split_fields(std::string_view line);

// A finite decimal number filling the whole field: "1.5", "-.64E-02", "+3", and the
// Fortran exponent "1.0D-03" of older record files; nullopt for anything else.
std::optional<double> parse_number(std::string_view field);

// The field quoted for a message, cut at 40 characters.
std::string quote(std::string_view field);

// Throws InputError "path:line:column: what" (line/column 0 = unknown).
[[noreturn]] void fail(const std::string& path, int line, int column, const std::string& what);

// Trimmed of surrounding white space.
std::string trim(std::string_view s);

}  // namespace mdem::records::text
