// scenario.yaml → a solver Model: structure template, materials, load, duration, output
// (docs/input-format.md, "scenario.yaml"). The only place that turns a scenario file into objects.
#pragma once
#include <string>
#include <vector>

#include "solver/model.hpp"

namespace mdem::app {

struct Scenario {
  solver::Model model;
  double frames_every = 0.01;     // s
  double series_every = 0.0005;   // s
  std::string record;             // what drives it, for the run facts ("sine 980 gal, 0.2 s", file name)
  std::vector<std::string> material_names;  // per division
  std::vector<std::string> warnings;        // said once at start (e.g. particle size ≠ calibration size)
};

// Reads and validates the whole file; any problem is an mdem::InputError naming
// file:line:column and the key.
Scenario load_scenario(const std::string& path);
Scenario load_scenario_text(const std::string& text, const std::string& name);

}  // namespace mdem::app
