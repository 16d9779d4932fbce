// `mdem run scenario.yaml -o run.h5`: load, build, step with progress, write run.h5 + run.xdmf.
// `mdem run --resume run.h5`: continue an interrupted or killed run from its checkpoint.
#pragma once
#include <cstdint>
#include <string>

namespace mdem::app {

struct RunArgs {
  std::string scenario;
  std::string output = "run.h5";
  std::string resume;                      // run.h5 to continue (then scenario and output are its own)
  std::string checkpoint_every = "10min";  // steps ("20000") or wall time ("30s", "10min", "1h"), or "off"
  // -1 (--threads auto): the usable cores (solver::usable_cores), adapted while running;
  // 0 (not given): as the scenario's `threads:` key says, else auto; N: at most N, adapted while
  // running (the governor steps down while fewer threads step faster), unless fixed_threads.
  int threads = 0;
  bool fixed_threads = false;  // --fixed-threads: the count throughout, never adapted
  double duration = 0.0;    // 0: as in the scenario; > 0 shortens (or lengthens) it
  bool quiet = false;
  std::string progress_every = "30s";  // a progress line this often when stderr is not a terminal, and in NAME.log
  std::string command_line;            // as typed, for NAME.log
  bool force = false;       // replace an earlier run at OUTPUT (never another kind of file)
  // Run a material on a packing it was not calibrated on (adapted, with a warning kept in
  // /meta/warnings) instead of stopping with an input error.
  bool allow_uncalibrated = false;
  std::string cache_dir;    // calibrations of mix.yaml materials; empty: default_cache_dir()
};

// Limits of a run, refused as input errors (docs/robustness.md, "Limits"): a run longer than
// kMaxSteps steps or with more than kMaxFrames frames is a typo in a duration, a time step, a
// density or a frame cadence far more often than a wish; a cadence shorter than Δt is a warning
// (a frame every step). Checkpoints: at least every kMinCheckpointSteps steps / seconds apart.
inline constexpr double kMaxSteps = 1e10;
inline constexpr double kMaxFrames = 1e5;
inline constexpr double kMaxSeriesRows = 1e8;  // ≈ 17 GB of /series at 21 series of 8 bytes
inline constexpr int64_t kMinCheckpointSteps = 100;
inline constexpr double kMinCheckpointSeconds = 1.0;

// --checkpoint-every: sets one of steps / seconds (the other 0); "off" or 0 sets neither.
// Anything else is an InputError.
// --threads: "auto" → -1, else a whole number from 1 to 1024; anything else is an InputError.
int parse_threads(const std::string& text);

void parse_checkpoint_every(const std::string& text, int64_t* steps, double* seconds);

// Returns the exit status: 0 finished, 3 interrupted (resumable), 4 unstable, 5 output failed
// (disk full, I/O error). Bad input, an unwritable output or a damaged file to resume throws InputError.
int run_command(const RunArgs& args);

}  // namespace mdem::app
