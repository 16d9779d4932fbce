// A calibration journal of another format (the checksum changed from FNV-1a to XXH3 in
// format 2) is refused with a message that names both formats, not taken as damaged.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "calibrate/journal.hpp"

namespace {

TEST(JournalFormat, AnOlderFormatIsRefusedByName) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(::testing::TempDir()) /
                        ("mdem_journal_format_" + std::to_string(::getpid()) + ".journal");
  {
    std::ofstream out(path, std::ios::binary);
    out << "MDEMJRN1" << std::string(40, '\x01');
  }
  try {
    mdem::calibrate::LabJournal journal(path.string());
    ADD_FAILURE() << "a format-1 journal was opened";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("format 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("reads format 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("remove it"), std::string::npos) << msg;
  }
  EXPECT_EQ(fs::file_size(path), 48u) << "the refused journal was changed";
  fs::remove(path);
}

}  // namespace
