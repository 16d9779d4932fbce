// `mdem calibrate mix.yaml -o material.yaml`: mix design → fitted MDEM micro-parameters (docs/calibration.md).
#pragma once
#include <string>

#include "calibrate/calibrate.hpp"

namespace mdem::app {

struct CalibrateArgs {
  std::string mix;      // mix.yaml
  std::string output;   // material.yaml to write (curves go beside it: <stem>.curves.csv, <stem>.curves.h5)
  int threads = 1;      // independent virtual tests in parallel; results do not depend on it; -1: the usable cores
  int seeds = 0;        // 0: as in mix.yaml
  bool strict = false;  // exit 1 when a target cannot be reached
  bool force = false;   // replace an earlier calibration at OUTPUT (never another kind of file)
};

// Runs the calibration; progress on stderr (only when it is a terminal), a summary on stdout.
// Returns the exit status: 0 when the targets are met (or when they are not and !strict),
// 1 when a target is not reachable and strict, 5 when the journal or a result cannot be written
// (disk full; the same command then resumes). Bad input, and an output path that is refused
// before any work (output_path.hpp), throw mdem::InputError (exit 2).
int calibrate_command(const CalibrateArgs& args);

// The steps of `mdem calibrate` that `mdem run` shares for a mix.yaml material (material_cache.hpp).
// calibrate::calibrate with finished virtual tests journalled in `journal_path` (an interrupted
// calibration resumes from it; "resuming: ..." on stderr when it holds tests); an error of the
// specimen is located at the mix file's key (`mix_path`).
calibrate::Calibration calibrate_journalled(const calibrate::Mix& mix, const std::string& mix_path,
                                            calibrate::CalibrationOptions options, const std::string& journal_path);
// Writes `material_path` and its curves beside it (<stem>.curves.csv, <stem>.curves.h5); returns
// the three paths written, the material file last (atomically).
std::vector<std::string> write_calibration(const calibrate::Calibration& c, const calibrate::CalibrationOptions& options,
                                           const std::string& material_path);

}  // namespace mdem::app
