// A scratch folder of the running test's own, removed at scope end.
#pragma once
#include <unistd.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace mdem::test {

// <tmp>/mdem_<Suite>.<Test>_<pid>: the test name keeps tests of one process apart, the pid
// keeps apart two runs of the same test (ctest -j, or two build trees on one machine).
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("mdem_" + std::string(info->test_suite_name()) + "." + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The whole text of a file ("" if it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `env mdem args` with stdout and stderr into out.txt / err.txt of dir; the exit status (-1: killed).
struct CliRun {
  int status;
  std::string out, err;
};
inline CliRun run_cli(const ScratchDir& dir, const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(MDEM_BINARY) + " " + args + " > " + (dir / "out.txt").string() +
                          " 2> " + (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(dir / "out.txt"), read_text(dir / "err.txt")};
}

}  // namespace mdem::test
