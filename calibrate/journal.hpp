// The calibration journal: every finished virtual lab test, appended to a file as soon as it
// ends, so that an interrupted or killed `mdem calibrate` keeps its work. A rerun with the
// same mix recalls each test whose inputs (specimen, material, kind, settings) are bit for
// bit those of a journalled one instead of simulating it; the fit then takes the same path
// and continues where the first run stopped. A torn last record (kill -9 mid-write) is
// dropped; anything else unreadable is an error.
#pragma once
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "calibrate/lab_test.hpp"

namespace mdem::calibrate {

class LabJournal {
 public:
  // Opens `path`, reading the tests it holds, or creates it.
  explicit LabJournal(std::string path);
  ~LabJournal();
  LabJournal(const LabJournal&) = delete;
  LabJournal& operator=(const LabJournal&) = delete;

  // The key of a test: a hash of everything run_lab_test reads.
  static uint64_t key(const LabSpecimen& specimen, const solver::Material& material, LabTestKind kind,
                      const LabSettings& settings);

  std::optional<LabResult> recall(uint64_t key) const;
  void record(uint64_t key, const LabResult& result);  // appended and flushed at once; thread-safe

  std::size_t loaded() const { return loaded_; }       // tests found in the file when opened
  int64_t recalled() const;                            // recall() hits so far
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::unordered_map<uint64_t, LabResult> tests_;
  std::size_t loaded_ = 0;
  mutable int64_t recalled_ = 0;
  mutable std::mutex mutex_;
};

// run_lab_test, or the journalled result of the same test (journal may be null).
LabResult run_or_recall(LabJournal* journal, const LabSpecimen& specimen, const solver::Material& material,
                        LabTestKind kind, const LabSettings& settings);

}  // namespace mdem::calibrate
