// Checkpoints (docs/robustness.md): everything the next step depends on, saved in the /checkpoint
// group of an HDF5 file and restored so that the steps after a resume are bit-identical.
// Internal to solver/ (it needs HDF5); the app sees only find_resume_point() in run.hpp.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "h5/file.hpp"
#include "solver/simulation.hpp"

namespace mdem::solver {

// The energy watchdog's accounts (run.cpp): kinetic energy may not exceed, by far, the energy at
// the start plus the work the loads have done since.
struct EnergyAccount {
  double initial = 0.0;        // kinetic + strain energy at t = 0 [J]
  double support_work = 0.0;   // work of the moving supports on the structure, summed per step [J]
  double body_work = 0.0;      // work of the body load, trapezoidal over series samples [J]
  double body_power = 0.0;     // body-load power at the last sample [W]
  double last_time = 0.0;      // time of that sample [s]
};

// What the run loop carries from one output to the next (run.cpp).
struct LoopState {
  int64_t total_steps = 0, frame_every = 1, series_every = 1;  // cadences in whole steps
  double step_loop_seconds = 0.0;                               // summed over all sessions
  EnergyAccount energy;
};

struct CheckpointInfo {
  int64_t steps = 0;
  double time = 0.0;
  LoopState loop;
  std::vector<std::string> row_names;  // appendable datasets of run.h5 ...
  std::vector<int64_t> rows;           // ... and their rows when the checkpoint was taken
};

// Writes /checkpoint (replacing none: the group must not exist yet) with a checksum over all of it.
void save_checkpoint(h5::File& f, const Simulation& sim, const LoopState& loop, const std::vector<std::string>& row_names,
                     const std::vector<int64_t>& rows);
// Reads /checkpoint and checks its checksum and shapes; throws std::runtime_error saying what is wrong.
CheckpointInfo verify_checkpoint(const h5::File& f);
// verify_checkpoint, then checks that sim was built from the same model (fingerprint, Δt, sizes)
// and puts the saved state into it.
CheckpointInfo restore_checkpoint(const h5::File& f, Simulation& sim);

// 64-bit fingerprint of everything in a model that the steps depend on (not the duration,
// thread count, name or scenario text), to refuse a resume whose inputs have changed.
uint64_t model_fingerprint(const Model& model);

}  // namespace mdem::solver
