// The physical range of every user-facing number of scenario.yaml, mix.yaml, material.yaml and
// sweep.yaml: one table, read through Node::number(Range) / Node::quantity(Dimension, Range)
// (app/yaml_reader.hpp), shown to users in docs/input-format.md, "Ranges".
// Design note: the ranges are what a real structure, mix or record can have, with room on both
// sides (a factor of 10–100 beyond anything built), so that only a slip of a unit or an exponent
// stops here; the sharper checks that depend on other keys (f_t < f'c, cover < width/2, a sine
// period against Δt) stay beside the keys they compare.
#pragma once
#include <limits>

#include "app/yaml_reader.hpp"

namespace mdem::app::ranges {

inline constexpr double kG = 9.80665;  // [m/s²] for the acceleration ranges

// Lengths [m].
inline constexpr Range disc_diameter{1e-4, 10.0, false, false, "mm", 1e-3};        // packing, ground, rebar discs, gravel
inline constexpr Range member_length{1e-3, 1000.0, false, false, "m", 1.0};       // width, height, span, thickness, ...
inline constexpr Range offset_length{0.0, 1000.0, false, false, "m", 1.0};        // footing, ground margin (0 allowed)
inline constexpr Range bar_diameter{1e-3, 0.2, false, false, "mm", 1e-3};         // rebar bars
inline constexpr Range bar_spacing{1e-3, 10.0, false, false, "mm", 1e-3};
inline constexpr Range opening{0.0, 1.0, false, false, "mm", 1e-3};              // softening_opening

// Times [s].
inline constexpr Range run_duration{0.0, 1e6, true, false, "s", 1.0};           // duration; sweep duration
inline constexpr Range load_time{0.0, 1e6, false, false, "s", 1.0};             // start, gravity_ramp
inline constexpr Range load_duration{0.0, 1e4, true, false, "s", 1.0};          // impulse duration
inline constexpr Range sine_period{1e-4, 1e4, false, false, "s", 1.0};
inline constexpr Range time_step{1e-12, 1.0, false, false, "s", 1.0};           // time_step.dt, record dt, resample
inline constexpr Range output_every{1e-9, 1e6, false, false, "s", 1.0};         // frames_every, series_every
inline constexpr Range wall_time{0.0, 1e9, false, false, "s", 1.0};             // material.yaml fit.wall_time
inline constexpr Range im_period{0.01, 10.0, false, false, "s", 1.0};           // sweep Sa(T1) period
inline constexpr Range period_window{0.01, 100.0, false, false, "s", 1.0};

// Loads.
inline constexpr Range acceleration{-10.0 * kG, 10.0 * kG, false, false, "g", kG};  // sine / impulse amplitude
inline constexpr Range pga{0.0, 10.0 * kG, true, false, "g", kG};                   // scale_to_pga, sweep levels
inline constexpr Range gravity{0.0, 10.0 * kG, false, false, "m/s2", 1.0};
inline constexpr Range scale_factor{-1000.0, 1000.0, false, false, "", 1.0};        // record `scale`
inline constexpr Range load_velocity{0.0, 100.0, true, false, "m/s", 1.0};          // platen, pushover speed
inline constexpr Range frequency{1e-3, 1e6, false, false, "Hz", 1.0};               // damping, actuator
inline constexpr Range deck_mass{1e-3, 1e9, false, false, "kg", 1.0};               // top_mass
inline constexpr Range axial_force{0.0, 1e10, false, false, "N", 1.0};
inline constexpr Range drift{0.0, 1.0, true, false, "", 1.0};                       // pushover, collapse drift
inline constexpr Range pushover_drift{0.0, 0.5, true, false, "", 1.0};
inline constexpr Range cycles{0.0, 1.25e5, true, false, "", 1.0};                   // sine cycles (400 samples each ≤ 5e7)
inline constexpr Range ramp_cycles{0.0, 1e5, false, false, "", 1.0};

// Numerics.
inline constexpr Range dt_safety{0.0, 1.0, true, false, "", 1.0};
inline constexpr Range dt_factor{0.0, 10.0, true, false, "", 1.0};
inline constexpr Range damping_ratio{0.0, 1.0, false, false, "", 1.0};

// Materials: mix.yaml, material.yaml target/measured, steel.
inline constexpr Range youngs_modulus{1e7, 1e12, false, false, "GPa", 1e9};
inline constexpr Range measured_modulus{0.0, 1e12, false, false, "GPa", 1e9};     // a measured value or std (may be 0)
inline constexpr Range density{100.0, 3e4, false, false, "kg/m3", 1.0};
inline constexpr Range disc_density{100.0, 6e4, false, false, "kg/m3", 1.0};     // ρ/φ of material.yaml's micro
inline constexpr Range poisson_ratio{-1.0, 0.5, true, true, "", 1.0};
inline constexpr Range measured_poisson{-10.0, 10.0, false, false, "", 1.0};     // what the gauge saw (> 0.5 after cracking)
inline constexpr Range measured_poisson_std{0.0, 10.0, false, false, "", 1.0};
inline constexpr Range strength{0.0, 1e10, true, false, "MPa", 1e6};            // a target f'c, f_t, f_y
inline constexpr Range measured_strength{0.0, 1e10, false, false, "MPa", 1e6};  // 0: not a target (tension only)
inline constexpr Range fracture_energy{0.0, 1e6, false, false, "J/m2", 1.0};
inline constexpr Range strain{0.0, 0.1, false, false, "", 1.0};                  // measured ε_c1 and its std
inline constexpr Range steel_modulus{1e9, 1e12, false, false, "GPa", 1e9};
inline constexpr Range rupture_strain{0.0, 1.0, true, true, "", 1.0};
inline constexpr Range bars_per_layer{0.0, 1000.0, true, false, "", 1.0};
inline constexpr Range strain_at_peak{0.0, 0.1, true, true, "", 1.0};          // mix ε_c1 target ("2.2 ‰")
inline constexpr Range passing{0.0, 1.0, false, false, "", 1.0};                 // grading, a fraction (or %)

// mix.yaml `model:` choices and material.yaml micro-parameters and derivation.
inline constexpr Range bonding_range{1.0, 3.0, true, false, "", 1.0};          // mix α
inline constexpr Range alpha{1.0, 3.0, false, false, "", 1.0};                 // material α
inline constexpr Range beta{1.0, 10.0, true, false, "", 1.0};
inline constexpr Range pore_share{0.0, 1.0, true, false, "", 1.0};
inline constexpr Range mix_dashpot_ratio{0.0, 0.7, false, false, "", 1.0};
inline constexpr Range mix_shear_ratio{0.0, 10.0, true, false, "", 1.0};
inline constexpr Range packing_fraction{0.0, 1.0, true, false, "", 1.0};
inline constexpr Range compression_peak_strain{0.0, 0.1, false, true, "", 1.0};
inline constexpr Range compression_shape{1.0, 20.0, true, false, "", 1.0};
inline constexpr Range bond_density{0.0, 100.0, true, false, "", 1.0};
inline constexpr Range stiffness_scale{0.0, 1e3, true, false, "", 1.0};
inline constexpr Range strain_limit{0.0, 1e3, true, false, "", 1.0};
inline constexpr Range contact_stiffness{0.0, 1e16, false, false, "N/m", 1.0};
inline constexpr Range pore_stiffness{0.0, 1e16, true, false, "N/m", 1.0};
inline constexpr Range cohesion{0.0, 1e12, false, false, "N", 1.0};
inline constexpr Range friction{0.0, 10.0, false, false, "", 1.0};              // μ of pores and contacts
inline constexpr Range wave_speed{0.0, 1e5, true, false, "m/s", 1.0};
inline constexpr Range derived_ratio{0.0, 1e6, false, false, "", 1.0};          // derivation and fit ratios

// Counts, checked as whole numbers before any cast.
inline constexpr int64_t kMaxSeed = (int64_t{1} << 53);  // exact in a double (sweep tables, run.h5)
inline constexpr int64_t kMaxCount = 1'000'000'000;      // evaluations, simulations of material.yaml's fit

// At most 10^7 discs in a structure or specimen (docs/performance.md: far beyond what runs in a
// day), checked before a template allocates any: no packing of discs no smaller than d_min puts
// more than area / (π d_min²/4) of them in a width × height box. InputError at `at`.
inline constexpr double kMaxDiscs = 1e7;
void check_disc_count(const Node& at, double width, double height, double d_min);

// The shortest time a load holds (a sine's period, an impulse's duration, twice a record's step)
// must span at least this many time steps, or the run cannot represent it.
inline constexpr double kMinStepsPerLoadTime = 20.0;

}  // namespace mdem::app::ranges
