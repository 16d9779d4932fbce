// scenario.yaml → a solver Model: structure template, materials, load, duration, output
// (docs/input-format.md, "scenario.yaml"). The only place that turns a scenario file into objects.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "app/yaml_reader.hpp"
#include "records/time_series.hpp"
#include "solver/model.hpp"

namespace mdem::app {

// The shortest time a load holds, which Δt must resolve (ranges::kMinStepsPerLoadTime; mdem run
// checks it once Δt is known): a sine's period, an impulse's duration, twice a record's step.
struct LoadTime {
  double seconds = 0.0;  // 0: no such load
  std::string what;      // "the sine's period"
  std::string at;        // "file:line:column: key: " of the key that sets it
};

struct Scenario {
  solver::Model model;
  double frames_every = 0.01;     // s
  double series_every = 0.0005;   // s
  std::string record;             // what drives it, for the run facts ("sine 980 gal, 0.2 s", file name)
  std::vector<std::string> material_names;  // per division
  std::vector<std::string> material_properties;  // per division: what its material is (E, f'c, f_t, G_f, ρ, packing)
  std::vector<std::string> warnings;        // said once at start (e.g. particle size ≠ calibration size)
  std::vector<std::string> facts;           // what the input built, printed and kept in /meta/facts (e.g. reinforcement)
  // "file:line:column: key: " of the keys whose sense is only known once Δt is (the step and
  // frame counts, run_command.cpp); "" for a key left at its default.
  std::string duration_at, dt_at, frames_every_at, series_every_at;
  LoadTime shortest_load;
};

struct ScenarioOptions {
  // A material used on another packing kind than the one it was calibrated on is an input
  // error unless this is set (`mdem run --allow-uncalibrated`); then it is adapted as before and
  // the warning kept in Scenario::warnings.
  bool allow_uncalibrated = false;
  // Where calibrations of mix.yaml materials are cached; empty: $XDG_CACHE_HOME/mdem, else
  // ~/.cache/mdem (material_cache.hpp).
  std::string cache_dir;
  int calibration_threads = 1;  // threads of an on-the-fly calibration
  // Says which cached material is used, or that one is being made (mdem run: stderr).
  std::function<void(const std::string&)> note;
};

// Reads and validates the whole file; any problem is an mdem::InputError naming
// file:line:column and the key.
Scenario load_scenario(const std::string& path, const ScenarioOptions& options = {});
Scenario load_scenario_text(const std::string& text, const std::string& name, const ScenarioOptions& options = {});

// The acceleration a load.ground_motion map gives, exactly as a run reads it (records read with
// their reader keys, then `scale` / `scale_to_pga`): `mdem sweep` measures a record's intensity
// with it. InputError located at the map's keys.
records::TimeSeries read_ground_motion(const Node& ground_motion);

}  // namespace mdem::app
