// One status line on a terminal (step, simulated time, steps/s, ETA, cracks), nothing otherwise.
#pragma once
#include <cstdio>
#include <string>

#include "solver/run.hpp"

namespace mdem::app {

// True when stderr is a terminal and the user did not ask for quiet.
bool progress_wanted(bool quiet);
void print_progress(const solver::Progress& p);
void end_progress_line();

}  // namespace mdem::app
