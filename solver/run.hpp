// Drives a Simulation to its end time with output at the chosen cadence (the run loop).
#pragma once
#include <atomic>
#include <functional>
#include <string>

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
};

struct RunOutcome {
  std::string status;             // "finished", "interrupted", "unstable: ..."
  bool complete = false;
  double step_loop_seconds = 0.0;
  int64_t steps = 0;
};

RunOutcome run(Simulation& sim, const RunOptions& options);

}  // namespace mdem::solver
