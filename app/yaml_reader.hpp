// Typed, located access to YAML input: every complaint is one line "file:line:column: key.path: ...".
#pragma once
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/units.hpp"
#include "mdem/input_error.hpp"

namespace mdem::app {

// The physical range of one key (SI), each end open or closed; `unit` and `scale` (SI per unit)
// say how the message writes it. The table of every key's range is app/input_ranges.hpp.
struct Range {
  double lo = 0.0, hi = 0.0;
  bool open_lo = false, open_hi = false;
  const char* unit = "";
  double scale = 1.0;
};

// A YAML node together with where it came from: the file, its key path ("load.ground_motion.amplitude",
// "seeds[2]"; "" for the root) and its 1-based line and column (0 when unknown). Every getter checks
// the node's type and value and throws mdem::InputError with the whole message line, e.g.
//   scenario.yaml:14:9: load.ground_motion.scale: expected a positive number, got "-1"
// Nothing is coerced: a value that is not exactly what was asked for is an error.
// Design note: loading rejects duplicate and non-scalar map keys once for the whole tree, which
// yaml-cpp accepts silently, so lookups can take the first match.
// The checks behind Node::number(Range) / quantity(Dimension, Range), for numbers that come from
// the command line: `v` inside `r`, and the range as the messages say it ("a positive time up to
// 1e+06 s").
bool inside(double v, const Range& r);
std::string range_text(Dimension d, const Range& r);

class Node {
 public:
  // Missing file, YAML syntax error, duplicate key → InputError with location.
  static Node load_file(const std::string& path);
  // `name` stands for the file in messages; relative paths resolve against its folder.
  static Node load_string(const std::string& text, const std::string& name);

  bool has(const std::string& key) const;                     // this is a map and holds key
  Node operator[](const std::string& key) const;              // required key; missing → error at this map
  std::optional<Node> optional(const std::string& key) const; // absent → nullopt; this must be a map
  // Rejects any key not listed, at that key's position: "unknown key `durtion`; did you mean `duration`?"
  // (nearest by edit distance, when close), else "valid keys are: ...".
  void allow_only(std::initializer_list<std::string_view> keys) const;

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool is_null() const;  // `key:` with no value, or `~`

  std::vector<Node> items() const;                            // list elements, paths "key[0]", "key[1]", ...
  std::vector<std::pair<std::string, Node>> entries() const;  // map entries in file order

  std::string text() const;  // any scalar, as written
  double number() const;     // plain finite number, no unit
  double quantity(Dimension d) const;  // "25 mm" → 0.025 (SI), via parse_quantity
  // The one checked conversion of a user-facing number: finite, inside the key's physical range
  // (app/input_ranges.hpp, the table docs/input-format.md "Ranges" shows), else an error at the
  // key: "expected a length from 0.1 to 10000 mm, got "1e9 m"". A slip of the exponent (1e300 GPa)
  // stops here, at its key, and not deep in a virtual test or as a step count.
  double number(const Range& r) const;               // plain number, no unit
  double quantity(Dimension d, const Range& r) const;  // with its unit
  int64_t integer() const;  // whole number, "3" (not "3.0")
  // A count from lo to hi, checked as a whole number before any cast to a narrower type.
  int64_t integer(int64_t lo, int64_t hi) const;
  bool boolean() const;     // yes/no, true/false, on/off (any case)
  // One of the listed words, returned as written: "expected one of triangular, random, got "trangular"".
  std::string choice(std::initializer_list<std::string_view> options) const;

  // A path written in this file, relative to the file's folder; absolute paths pass unchanged.
  std::string resolve_path(const std::string& relative) const;

  [[noreturn]] void fail(const std::string& what) const;  // throws "file:L:C: path: what"

  const std::string& file() const;
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const YAML::Node& raw() const { return node_; }

 private:
  struct Source {
    std::string file;
    std::string folder;
  };
  Node(YAML::Node node, std::shared_ptr<const Source> source, std::string path, int line, int column);
  Node child(const YAML::Node& node, std::string path, const YAML::Node* key) const;
  std::string describe() const;  // what was found, for "got ..."
  void require_map() const;

  YAML::Node node_;
  std::shared_ptr<const Source> source_;
  std::string path_;
  int line_ = 0;
  int column_ = 0;
};

// An InputError raised by a library that knows no YAML (structures/, calibrate/), whose message
// starts with the key it is about ("structure.span: expected more than ..."), rethrown with the
// file:line:column of that key: "s.yaml:5:9: structure.span: expected more than ...". The key is
// looked up from `root`, after renaming a leading library prefix by `aliases` (e.g. the
// packing of a calibration specimen is the mix file's "gravel"); a key only partly in the file
// takes the place of its deepest part that is, one not in it at all the file alone. A message
// that already names the file passes unchanged.
[[noreturn]] void rethrow_located(const Node& root, const InputError& e,
                                  std::initializer_list<std::pair<std::string_view, std::string_view>> aliases = {});

}  // namespace mdem::app
