// Paths of the bundled records and a self-deleting temporary file for bad-input tests.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace mdem::records::testing {

inline std::string bundled(const std::string& name) { return std::string(MDEM_SOURCE_DIR) + "/records/data/" + name; }

// A file named after the running test (unique per process), removed at scope end.
class TempFile {
 public:
  TempFile(const std::string& suffix, const std::string& content) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (std::filesystem::temp_directory_path() /
             ("mdem_records_" + std::string(info->name()) + "_" + std::to_string(::getpid()) + suffix))
                .string();
    std::ofstream(path_, std::ios::binary) << content;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace mdem::records::testing
