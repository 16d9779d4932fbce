// Errors a user can cause (bad file, bad value): one line, exit status 2 at the CLI.
#pragma once
#include <stdexcept>
#include <string>

namespace mdem {

// The message is already the whole line the user sees, e.g.
// "scenario.yaml:14:9: load.ground_motion.scale: expected a positive number, got \"-1\"".
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& line) : std::runtime_error(line) {}
};

// Formats "file:line:column: key: message"; line/column are 1-based, 0 means unknown.
inline std::string input_location(const std::string& file, int line, int column, const std::string& key) {
  std::string s = file;
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  if (column > 0) {
    s += ':';
    s += std::to_string(column);
  }
  s += ": ";
  if (!key.empty()) {
    s += key;
    s += ": ";
  }
  return s;
}

}  // namespace mdem
