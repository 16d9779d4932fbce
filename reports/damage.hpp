// Damage measures read off run.h5: broken pore-springs per division, crack density, drift,
// and the damage state they imply (docs/report.md lists the thresholds).
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "reports/run_file.hpp"

namespace mdem::reports {

enum class DamageState { none, slight, moderate, severe, collapse };
const char* to_string(DamageState s);

// Upper bounds (exclusive) of the states none, slight, moderate, severe; at or above the
// last bound the state is collapse. damage_index = broken / initial pore-springs; drift =
// max |top_displacement| / structure height.
struct DamageThresholds {
  std::array<double, 4> damage_index{0.005, 0.05, 0.15, 0.40};
  std::array<double, 4> drift{0.001, 0.005, 0.01, 0.02};
};
inline constexpr DamageThresholds damage_thresholds{};
// Where each bound of damage_thresholds comes from, said in the report beside the numbers.
// The drift bounds 0.5 %, 1 % and 2 % are the transient drifts FEMA 356 (2000) Table C1-3
// gives as typical of concrete walls at Immediate Occupancy, Life Safety and Collapse
// Prevention (indicative values, not acceptance criteria; its concrete frames have 1/2/4 %,
// which mdem does not switch to). The 0.1 % bound and every damage-index bound are mdem's own.
struct ThresholdBasis {
  std::array<const char*, 4> damage_index, drift;
};
inline constexpr ThresholdBasis damage_threshold_basis{
    {"mdem's own bound", "mdem's own bound", "mdem's own bound", "mdem's own bound"},
    {"mdem's own bound", "FEMA 356 Table C1-3, concrete walls, Immediate Occupancy (0.5 % transient drift)",
     "FEMA 356 Table C1-3, concrete walls, Life Safety (1 % transient drift)",
     "FEMA 356 Table C1-3, concrete walls, Collapse Prevention (2 % transient drift)"}};
DamageState classify(double value, const std::array<double, 4>& upper_bounds);

// Area a disc stands for in a triangular packing: its hexagonal cell (2r)²·√3/2 = πr²/0.9069.
double cell_area(double radius);

struct DivisionDamage {
  std::string name;
  std::size_t particles = 0, bonds = 0;
  std::size_t cracks_tension = 0, cracks_shear = 0;
  double damage_index = 0;   // broken / initial pore-springs of the division
  double area = 0;           // m², Σ cell_area(r) over the division's discs
  double crack_density = 0;  // broken pore-springs per m² of area
  DamageState state = DamageState::none;  // from damage_index
  // A support, not a member: no pore-springs, or every disc a support disc (the "ground").
  // The report lists it apart from the members' table.
  bool support = false;
};

// Extent of the free (non-support) discs at t=0, edges included [m].
struct Extent {
  double x_min = 0, x_max = 0, z_min = 0, z_max = 0;
  double width() const { return x_max - x_min; }
  double height() const { return z_max - z_min; }
};
Extent free_disc_extent(const RunFile& run);

struct RunSummary {
  std::string file, label;
  std::string scenario_name, status;
  bool complete = false;
  long long steps = 0;
  double dt = 0, end_time = 0, time_reached = 0;
  std::size_t particles = 0, bonds = 0, frames = 0;
  std::size_t cracks_tension = 0, cracks_shear = 0;
  std::size_t lost_discs = 0;  // /meta/lost_discs: fell or were flung off the model, frozen
  double damage_index = 0, area = 0, crack_density = 0;
  double structure_height = 0, structure_width = 0;  // m, free discs at t=0
  std::optional<double> max_drift, residual_drift;   // absent without /series/top_displacement
  std::optional<double> peak_base_shear;             // N, absent without /series/base_shear
  std::optional<double> peak_top_displacement;       // m, max |top_displacement|, absent without the series
  // A pushover (/series/actuator_force, actuator_displacement, /meta actuator_height): the envelope
  // in the push direction (the force at each new largest drift), its peak, the yield drift of the
  // equivalent elasto-plastic curve (Park 1988: the secant through 0.75·peak, extended to the
  // peak), the ultimate drift (where the envelope first falls below 0.8·peak after it, or the last
  // drift reached), the strength loss at the last drift, and the drift up to which the test was
  // quasi-static (kinetic energy below 1 kJ; after that the force is an impact, not a resistance).
  struct Pushover {
    double height = 0, peak_force = 0, peak_drift = 0, yield_drift = 0, ultimate_drift = 0, strength_loss = 0;
    double quasi_static_drift = 0;
    bool ultimate_reached = false;  // the envelope fell below 0.8·peak
    std::vector<double> drift, force;  // the envelope
  };
  std::optional<Pushover> pushover;
  std::optional<double> fracture_work;               // J dissipated by cracking at the end, /series/fracture_work
  std::optional<double> crushing_work;               // J dissipated by crushing at the end, /series/crushing_work
  DamageState state_by_index = DamageState::none;
  std::optional<DamageState> state_by_drift;
  DamageState state = DamageState::none;  // the worse of the two
  std::vector<DivisionDamage> divisions;
};

// Cracks come from /cracks (each bond counted once, at its first row); drift from
// /series/top_displacement; residual drift = |mean of the last ⌈0.05·S⌉ samples| / height.
RunSummary summarize(const RunFile& run);

}  // namespace mdem::reports
