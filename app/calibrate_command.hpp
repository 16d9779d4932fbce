// `mdem calibrate mix.yaml -o material.yaml`: mix design → fitted MDEM micro-parameters (docs/calibration.md).
#pragma once
#include <string>

namespace mdem::app {

struct CalibrateArgs {
  std::string mix;      // mix.yaml
  std::string output;   // material.yaml to write (curves go beside it: <stem>.curves.csv, <stem>.curves.h5)
  int threads = 1;      // independent virtual tests in parallel; results do not depend on it
  int seeds = 0;        // 0: as in mix.yaml
  bool strict = false;  // exit 1 when a target cannot be reached
};

// Runs the calibration; progress on stderr (only when it is a terminal), a summary on stdout.
// Returns the exit status: 0 when the targets are met (or when they are not and !strict),
// 1 when a target is not reachable and strict. Bad input throws mdem::InputError (exit 2).
int calibrate_command(const CalibrateArgs& args);

}  // namespace mdem::app
