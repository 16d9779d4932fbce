// Node: yaml-cpp with file, key path and 1-based marks kept beside every value; see docs/input-format.md#errors.
#include "app/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

namespace mdem::app {
namespace {

// yaml-cpp marks are 0-based and -1 when unknown; ours are 1-based and 0 when unknown.
int one_based(int mark) { return mark >= 0 ? mark + 1 : 0; }

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::optional<double> parse_number(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The closest option, if it is close enough to be a likely typo (a third of the word's letters).
std::optional<std::string_view> nearest(std::string_view word, std::initializer_list<std::string_view> options) {
  std::optional<std::string_view> best;
  size_t best_distance = std::max<size_t>(1, word.size() / 3) + 1;
  for (std::string_view option : options) {
    const size_t d = edit_distance(word, option);
    if (d < best_distance) {
      best = option;
      best_distance = d;
    }
  }
  return best;
}

std::string listed(std::initializer_list<std::string_view> words) {
  std::string s;
  for (std::string_view w : words) s += (s.empty() ? "" : ", ") + std::string(w);
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

Node::Node(YAML::Node node, std::shared_ptr<const Source> source, std::string path, int line, int column)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)), line_(line), column_(column) {}

// An empty value (`key:`) has a mark on the following line, so a null child takes its key's mark
// (or, in a list, the list's): the user then sees the line where the value is missing.
Node Node::child(const YAML::Node& node, std::string path, const YAML::Node* key) const {
  int line = one_based(node.Mark().line), column = one_based(node.Mark().column);
  if (node.IsNull() || line == 0) {
    line = key ? one_based(key->Mark().line) : line_;
    column = key ? one_based(key->Mark().column) : column_;
  }
  return Node(node, source_, std::move(path), line, column);
}

Node Node::load_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(input_location(path, 0, 0, "") + "file not found");
  if (fs::is_directory(path, ec)) throw InputError(input_location(path, 0, 0, "") + "is a folder, not a file");
  // A FIFO or a device would block the read, or never end: every YAML input is a regular file.
  if (!fs::is_regular_file(path, ec))
    throw InputError(input_location(path, 0, 0, "") + "is a device, FIFO or socket, not a file; give the file itself");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(input_location(path, 0, 0, "") + "cannot read file");
  return load_string(text.str(), path);
}

Node Node::load_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(input_location(name, one_based(e.mark.line), one_based(e.mark.column), "") + "invalid YAML: " +
                     e.msg);
  }
  auto source = std::make_shared<const Source>(
      Source{name, std::filesystem::path(name).parent_path().string()});
  const int line = one_based(root.Mark().line), column = one_based(root.Mark().column);
  Node top(root, source, "", line ? line : 1, line ? column : 1);

  // Checked once here so that lookups may take the first match; the depth limit stops alias cycles,
  // the node budget alias bombs (`b: [*a, *a, ...]` nine levels deep is 10^9 nodes to walk, each
  // alias expanded again): no real input comes near kMaxNodes.
  constexpr std::size_t kMaxNodes = 100'000;
  std::size_t visited = 0;
  const auto check = [&visited](const auto& self, const Node& n, int depth) -> void {
    if (depth > 100) n.fail("nested too deeply");
    if (++visited > kMaxNodes)
      n.fail("the file expands to more than " + std::to_string(kMaxNodes) +
             " YAML values (aliases of aliases, an alias bomb?); expected a plain input");
    if (n.is_sequence()) {
      for (const Node& item : n.items()) self(self, item, depth + 1);
      return;
    }
    if (!n.is_map()) return;
    std::map<std::string, int> first_line;
    for (auto it = n.raw().begin(); it != n.raw().end(); ++it) {
      const Node key(it->first, n.source_, n.path_, one_based(it->first.Mark().line),
                     one_based(it->first.Mark().column));
      if (!it->first.IsScalar()) key.fail("expected a plain key, got " + key.describe());
      const auto [at, inserted] = first_line.emplace(it->first.Scalar(), key.line());
      if (!inserted) {
        key.fail("duplicate key `" + it->first.Scalar() + "` (first given on line " + std::to_string(at->second) + ")");
      }
      self(self, n.child(it->second, join(n.path_, it->first.Scalar()), &it->first), depth + 1);
    }
  };
  check(check, top, 0);
  return top;
}

bool Node::is_map() const { return node_.IsMap(); }
bool Node::is_sequence() const { return node_.IsSequence(); }
bool Node::is_scalar() const { return node_.IsScalar(); }
bool Node::is_null() const { return node_.IsNull(); }
const std::string& Node::file() const { return source_->file; }

std::string Node::describe() const {
  if (is_map()) return "a map";
  if (is_sequence()) return "a list";
  if (!is_scalar()) return "nothing";
  std::string s;
  for (char c : node_.Scalar()) s += (c == '\n') ? std::string("\\n") : std::string(1, c);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return "\"" + s + "\"";
}

void rethrow_located(const Node& root, const InputError& e,
                     std::initializer_list<std::pair<std::string_view, std::string_view>> aliases) {
  const std::string msg = e.what();
  const std::string& file = root.file();
  if (msg.rfind(file + ":", 0) == 0) throw e;
  const std::size_t colon = msg.find(": ");
  std::string key = colon == std::string::npos ? std::string() : msg.substr(0, colon);
  if (key.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.[]") != std::string::npos)
    key.clear();
  for (const auto& [from, to] : aliases) {
    if (key == from || key.rfind(std::string(from) + ".", 0) == 0 || key.rfind(std::string(from) + "[", 0) == 0) {
      key = std::string(to) + key.substr(from.size());
      break;
    }
  }
  // Walk "a.b[2].c" as far as the file has it. (emplace, never assignment: assigning a
  // YAML::Node writes into the tree it refers to.)
  std::optional<Node> at;
  std::optional<Node> cur(root);
  std::size_t p = 0;
  while (p < key.size()) {
    const std::size_t end = key.find_first_of(".[", p);
    const std::string name = key.substr(p, end == std::string::npos ? std::string::npos : end - p);
    if (!cur->is_map() || !cur->has(name)) break;
    cur.emplace((*cur)[name]);
    at.emplace(*cur);
    p = end == std::string::npos ? key.size() : end;
    bool stop = false;
    while (!stop && p < key.size() && key[p] == '[') {
      const std::size_t close = key.find(']', p);
      const std::string digits = close == std::string::npos ? "" : key.substr(p + 1, close - p - 1);
      if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos ||
          !cur->is_sequence()) {
        stop = true;
        break;
      }
      const auto items = cur->items();
      const std::size_t k = std::stoul(digits);
      if (k >= items.size()) {
        stop = true;
        break;
      }
      cur.emplace(items[k]);
      at.emplace(*cur);
      p = close + 1;
    }
    if (stop || (p < key.size() && key[p] != '.')) break;
    if (p < key.size()) ++p;
  }
  // The library's own key stays in the message: it is what the user reads.
  if (at) throw InputError(input_location(file, at->line(), at->column(), "") + msg);
  throw InputError(input_location(file, 0, 0, "") + msg);
}

void Node::fail(const std::string& what) const {
  throw InputError(input_location(file(), line_, column_, path_) + what);
}

void Node::require_map() const {
  if (!is_map()) fail("expected a map, got " + describe());
}

bool Node::has(const std::string& key) const { return is_map() && optional(key).has_value(); }

std::optional<Node> Node::optional(const std::string& key) const {
  require_map();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return child(it->second, join(path_, key), &it->first);
  }
  return std::nullopt;
}

Node Node::operator[](const std::string& key) const {
  auto found = optional(key);
  if (!found) fail("missing required key `" + key + "`");
  return *found;
}

void Node::allow_only(std::initializer_list<std::string_view> keys) const {
  require_map();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string& name = it->first.Scalar();
    if (std::find(keys.begin(), keys.end(), name) != keys.end()) continue;
    const Node key(it->first, source_, path_, one_based(it->first.Mark().line), one_based(it->first.Mark().column));
    if (auto close = nearest(name, keys)) key.fail("unknown key `" + name + "`; did you mean `" + std::string(*close) + "`?");
    key.fail("unknown key `" + name + "`; valid keys are: " + listed(keys));
  }
}

std::vector<Node> Node::items() const {
  if (!is_sequence()) fail("expected a list, got " + describe());
  std::vector<Node> out;
  out.reserve(node_.size());
  for (const YAML::Node& item : node_) {
    out.push_back(child(item, path_ + "[" + std::to_string(out.size()) + "]", nullptr));
  }
  return out;
}

std::vector<std::pair<std::string, Node>> Node::entries() const {
  require_map();
  std::vector<std::pair<std::string, Node>> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string& key = it->first.Scalar();
    out.emplace_back(key, child(it->second, join(path_, key), &it->first));
  }
  return out;
}

std::string Node::text() const {
  if (!is_scalar()) fail("expected a text value, got " + describe());
  return node_.Scalar();
}

double Node::number() const {
  if (!is_scalar()) fail("expected a number, got " + describe());
  const auto v = parse_number(node_.Scalar());
  if (!v) fail("expected a number, got " + describe());
  return *v;
}

double Node::quantity(Dimension d) const {
  if (!is_scalar()) fail("expected " + std::string(dimension_name(d)) + ", got " + describe());
  try {
    return parse_quantity(node_.Scalar(), d);
  } catch (const UnitError& e) {
    fail(e.what());
  }
}

namespace {
// "a length" → "a positive length"; a plain number is just "a positive number".
std::string qualified(std::string_view adjective, Dimension d) {
  if (d == Dimension::dimensionless) return std::string(adjective) + " number";
  const std::string_view name = dimension_name(d);
  return std::string(adjective) + " " + std::string(name.substr(name.find(' ') + 1));
}
}  // namespace

// "a length" → "a positive length up to 1000 m"; "a number from 1 to 3"; "a number in (1, 10]".
std::string range_text(Dimension d, const Range& r) {
  const auto end = [&](double v) { return fmt::format("{:g}", v / r.scale); };
  const std::string unit = *r.unit ? std::string(" ") + r.unit : std::string();
  if (r.lo == 0.0)
    return qualified(r.open_lo ? "a positive" : "a non-negative", d) + (r.open_hi ? " below " : " up to ") + end(r.hi) + unit;
  const std::string noun = d == Dimension::dimensionless ? "a number" : std::string(dimension_name(d));
  if (!r.open_lo && !r.open_hi) return noun + " from " + end(r.lo) + " to " + end(r.hi) + unit;
  return noun + " in " + (r.open_lo ? "(" : "[") + end(r.lo) + ", " + end(r.hi) + (r.open_hi ? ")" : "]") + unit;
}


bool inside(double v, const Range& r) {
  return (r.open_lo ? v > r.lo : v >= r.lo) && (r.open_hi ? v < r.hi : v <= r.hi);
}

double Node::number(const Range& r) const {
  const double v = number();
  if (!inside(v, r)) fail("expected " + range_text(Dimension::dimensionless, r) + ", got " + describe());
  return v;
}

double Node::quantity(Dimension d, const Range& r) const {
  const double v = quantity(d);
  if (!inside(v, r)) fail("expected " + range_text(d, r) + ", got " + describe());
  return v;
}

int64_t Node::integer(int64_t lo, int64_t hi) const {
  const int64_t v = integer();
  if (v < lo || v > hi) fail(fmt::format("expected a whole number from {} to {}, got {}", lo, hi, describe()));
  return v;
}

int64_t Node::integer() const {
  if (!is_scalar()) fail("expected a whole number, got " + describe());
  std::string_view s = node_.Scalar();
  if (s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-') s.remove_prefix(1);
  int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) fail("expected a whole number, got " + describe());
  return v;
}

bool Node::boolean() const {
  if (is_scalar()) {
    const std::string s = lower(node_.Scalar());
    if (s == "yes" || s == "true" || s == "on") return true;
    if (s == "no" || s == "false" || s == "off") return false;
  }
  fail("expected yes or no (true/false, on/off), got " + describe());
}

std::string Node::choice(std::initializer_list<std::string_view> options) const {
  if (is_scalar()) {
    const std::string& s = node_.Scalar();
    if (std::find(options.begin(), options.end(), s) != options.end()) return s;
  }
  std::string message = "expected one of " + listed(options) + ", got " + describe();
  if (is_scalar()) {
    if (auto close = nearest(node_.Scalar(), options)) message += "; did you mean `" + std::string(*close) + "`?";
  }
  fail(message);
}

std::string Node::resolve_path(const std::string& relative) const {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(source_->folder) / p).lexically_normal().string();
}

}  // namespace mdem::app
