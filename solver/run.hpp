// Drives a Simulation to its end time with output at the chosen cadence (the run loop), with
// checkpoints, resume, the energy watchdog and output checks (docs/robustness.md).
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "solver/simulation.hpp"

namespace mdem::solver {

struct Progress {
  int64_t step, total_steps;
  double time, end_time, steps_per_second;
  int64_t cracks;
};

struct RunOptions {
  std::string output;             // run.h5 path
  double frames_every = 0.01;     // s
  double series_every = 0.0005;   // s
  std::function<void(const Progress&)> progress;  // called about every 0.5 s of wall time
  const std::atomic<bool>* stop = nullptr;       // set by a signal handler: checkpoint and stop
  int64_t stop_at_step = 0;       // stop as on a signal once this step is done (0: never); batch slots, tests
  // Periodic checkpoints into NAME.checkpoint, whichever comes first; 0 switches either off.
  // A stop always leaves a checkpoint in NAME itself.
  int64_t checkpoint_steps = 0;       // every this many steps
  double checkpoint_seconds = 0.0;    // every this much wall time [s] (mdem run: 10 min)
  // Continue from this checkpoint (find_resume_point().source) instead of starting at t = 0.
  // The Simulation must be built from the same model; frames_every and series_every are then
  // taken from the checkpoint.
  std::string resume_from;
  std::string scenario_path;      // written to /meta so that a resume resolves relative paths alike
  // What the input said at the start that a reader of the results must know (a material used
  // at another particle size, ...): kept in /meta/warnings, shown in the report.
  std::vector<std::string> warnings;
  // What the input built that is not in the model's arrays (the reinforcement and its ratio, ...):
  // kept in /meta/facts, listed in the report.
  std::vector<std::string> facts;
  // > 1: a ThreadGovernor (solver/threads.hpp) may change the thread count between 1 and this
  // while the run goes on, starting at the model's; the changes go to /meta thread_history.
  int adapt_threads = 0;
  // Per division: its material as the scenario names it, and that material's macroscopic
  // properties (/divisions/material, /divisions/properties; shown in the report).
  std::vector<std::string> division_materials, division_properties;
  std::function<void(const std::string&)> thread_change;  // told of each change, e.g. for stderr
};

struct RunOutcome {
  // "finished", "interrupted", "unstable: ..." or "output failed: ..." (disk full, I/O error).
  std::string status;
  bool complete = false;
  // A checkpoint holds the state where it stopped: `mdem run --resume NAME` continues.
  bool resumable = false;
  bool output_failed = false;
  std::string written;            // the file left behind: NAME, or NAME.partial after an output failure
  double step_loop_seconds = 0.0;
  int64_t steps = 0;
  int64_t checkpoints = 0;        // periodic checkpoints written in this session
  std::vector<std::string> warnings;  // e.g. run.xdmf could not be written (run.h5 is whole)
  std::string thread_history;     // the thread counts used and when they changed
  int final_threads = 1;
};

RunOutcome run(Simulation& sim, const RunOptions& options);

// Where `mdem run --resume NAME` continues: NAME itself (left by a stop) or NAME.checkpoint
// (left by periodic checkpoints when the process was killed), whichever is further on.
struct ResumePoint {
  std::string source;             // the file holding the checkpoint
  int64_t steps = 0;
  double time = 0.0, end_time = 0.0;
  std::string scenario, scenario_path, status;  // from its /meta
  int threads = 1;
  std::vector<std::string> notes; // candidates passed over, and why (e.g. "run.h5: damaged: ...")
};
// Opens and verifies the candidates; InputError naming each one's problem when none can be resumed
// (missing, damaged or truncated, complete, no checkpoint).
ResumePoint find_resume_point(const std::string& output);

// Before the run: the output folder exists and is writable, the output is not in use by another
// run and is not some other kind of file, and the disk has room for the fixed datasets, a few
// frames and a checkpoint. Throws InputError otherwise; returns warnings (the whole run may not fit,
// a checkpoint of an earlier run will be replaced).
std::vector<std::string> check_output(const Simulation& sim, const RunOptions& options);

}  // namespace mdem::solver
