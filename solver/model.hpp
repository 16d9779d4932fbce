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

struct Loads {
  double gravity = standard_gravity;    // g [m/s²], along −z; 0 switches it off
  double gravity_ramp = 0.0;            // time over which gravity rises linearly to g [s]
  GroundMotion ground;
  std::vector<SupportMotion> supports;  // per support group (index g−1); missing → fixed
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
