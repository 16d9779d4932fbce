// `mdem sweep sweep.yaml -o DIR/`: every (record, level, seed) of a sweep file is one ordinary
// `mdem run`, run as a child process under DIR/runs/<name>/ (run.h5, run.log, scenario.yaml,
// summary.json); the table of all runs is DIR/sweep.h5 and DIR/sweep.csv (docs/sweep.md).
// Without MPI, --jobs children at a time; under `mpirun`, rank 0 hands runs out from a queue to
// every rank (itself included) as they ask. Resumable: a rerun skips finished runs and resumes
// interrupted ones.
#pragma once
#include <string>

namespace mdem::app {

struct SweepArgs {
  std::string sweep_file;
  std::string output;        // DIR
  int jobs = 0;              // children at a time (per rank under MPI); 0: the usable cores (MPI: 1)
  bool force = false;        // start over: remove DIR's earlier runs and table
  std::string command_line;  // for DIR/sweep.log
};

// Exit status: 0 when every run has a row (finished, unstable or failed runs alike: none is
// fatal), 1 when the sweep itself could not go on. Bad input throws InputError (exit 2).
int sweep_command(const SweepArgs& args);

// The MPI library mdem was built with ("Open MPI v4.1.4, ..."), or "" without MPI.
std::string mpi_library_version();

}  // namespace mdem::app
