// Everything the solver needs to run: geometry, materials, loads and settings (SI units).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mdem/constants.hpp"
#include "mdem/sampled_motion.hpp"
#include "solver/assembly.hpp"
#include "solver/material.hpp"

namespace mdem::solver {

// A motion sampled at a fixed step, a, v, u consistent (include/mdem/sampled_motion.hpp;
// records/ makes it). The solver reads acc_at, vel_at, disp_at: the exact integrals of the
// piecewise-linear acceleration between samples.
using mdem::SampledMotion;

// Where a ground motion enters (paper §2(4)): prescribed motion of the `ground` supports,
// or an inertial body force −m·a_g(t) on every free element (eq. 8–9).
enum class MotionApply : uint8_t { none, support, body };

struct GroundMotion {
  MotionApply apply = MotionApply::none;
  SampledMotion x, z;
};

// Motion of one support group.
struct SupportMotion {
  enum class Kind : uint8_t { fixed, ground, constant_velocity } kind = Kind::fixed;
  double vx = 0.0, vz = 0.0;  // constant_velocity [m/s]
};

// Quasi-static test of a member (docs/method.md, "Loads"): an actuator that drives the mean
// horizontal displacement of one division (the cap) along a prescribed history, and a constant
// axial force on it. The actuator is a stiff spring and dashpot between the target and the
// division's centre of mass, K = M·(2π·f_a)², C = 2·sqrt(K·M) (critically damped), its force
// spread over the division's discs in proportion to their mass, as an acceleration of the body
// would be; so the cap is pushed, not held: it rotates and moves vertically freely.
struct Actuator {
  int32_t division = -1;            // -1: none
  std::vector<double> time, target; // piecewise-linear target displacement [s], [m]; constant after the last
  double frequency = 50.0;          // f_a [Hz]: the actuator–cap oscillator, well above the member's modes
  double axial_force = 0.0;         // downward force on the division [N], ramped with gravity
};

struct Loads {
  double gravity = standard_gravity;    // g [m/s²], along −z; 0 switches it off
  double gravity_ramp = 0.0;            // time over which gravity rises linearly to g [s]
  GroundMotion ground;
  std::vector<SupportMotion> supports;  // per support group (index g−1); missing → fixed
  Actuator actuator;
};

struct Settings {
  double duration = 0.1;             // simulated time [s]
  double dt = 0.0;                   // 0: automatic (eq. 11 and spring–mass limit)
  double dt_safety = 0.5;            // fraction of the spring–mass limit sqrt(m/Σk)
  double dt_factor = 1.0;            // multiplies the chosen Δt (testing; > 1 is unsafe)
  double damping_ratio = 0.0;        // C_i = 2ζω m_i, D_i = 2ζω I_i (eq. 1–2)
  double damping_frequency = 5.0;    // ω = 2π·f of that mass-proportional damping [Hz]
  double skin = 0.0;                 // Verlet skin [m]; 0: 0.2 × smallest radius
  int threads = 1;
  uint64_t seed = 1;
  double bounds_margin = 10.0;       // watchdog: discs may leave the initial box by this × its size
};

struct Model {
  std::string name;
  std::string scenario_text;          // the input, copied to run.h5 /meta
  Assembly assembly;
  std::vector<Material> materials;    // one per division (assembly.division_names)
  // Optional extra mass per disc [kg]: superimposed load (floor slab, bridge deck) carried by
  // the structure; it adds weight and inertia, no stiffness. Empty: none.
  std::vector<double> added_mass;
  Loads loads;
  Settings settings;
};

}  // namespace mdem::solver
