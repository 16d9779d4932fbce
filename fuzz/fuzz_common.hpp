// What every harness shares: the outcome policy (InputError is a fine answer, anything else
// escaping is a bug) and a per-process scratch file for readers that take a path.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "mdem/input_error.hpp"

namespace mdem::fuzz {

// Runs f(); an mdem::InputError is the expected answer to bad input. Any other exception
// leaving the reader is a bug (a user would see it as a crash, not as "file:line: ..."),
// so the harness aborts and libFuzzer saves the input as a crash.
// MDEM_FUZZ_VERBOSE=1 prints each outcome (to check what a seed or a reproducer reaches).
inline bool verbose() {
  static const bool v = [] {
    const char* e = std::getenv("MDEM_FUZZ_VERBOSE");
    return e && *e && std::string(e) != "0";
  }();
  return v;
}

template <typename F>
void expect_input_error_only(const char* what, F&& f) {
  try {
    f();
    if (verbose()) std::fprintf(stderr, "%s: accepted\n", what);
  } catch (const mdem::InputError& e) {
    if (verbose()) std::fprintf(stderr, "%s: InputError: %s\n", what, e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n%s: escaped an exception that is not mdem::InputError: %s\n", what, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "\n%s: escaped an exception of unknown type\n", what);
    std::abort();
  }
}

// A file under $TMPDIR/mdem-fuzz-<pid>/ (default /tmp) that each run overwrites. One per
// process, so parallel fuzzers (-jobs, -fork) never share it. The folder goes at a normal
// exit; after a crash it stays, which is why run_fuzzers.sh points TMPDIR at its work folder.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name) {
    dir_ = std::filesystem::temp_directory_path() / ("mdem-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / name).string();
  }
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::string& write(const uint8_t* data, size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::fprintf(stderr, "cannot write the scratch file %s\n", path_.c_str());
      std::abort();
    }
    return path_;
  }

 private:
  std::filesystem::path dir_;
  std::string path_;
};

}  // namespace mdem::fuzz
