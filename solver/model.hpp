// Everything the solver needs to run: geometry, materials, loads and settings (SI units).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mdem/constants.hpp"
#include "solver/assembly.hpp"
#include "solver/material.hpp"

namespace mdem::solver {

// A motion sampled at a fixed step: acceleration, velocity and displacement consistent
// with each other (records/ integrates the piecewise-linear acceleration exactly and
// baseline-corrects). Between samples a is linear, v quadratic and u cubic — the same exact
// integrals — so supports driven by u(t) at any Δt feel the record's acceleration, not a jolt
// at every sample (which linear interpolation of u would give: v piecewise constant).
// After the end: a = 0, v and u hold their last values.
struct SampledMotion {
  double dt = 0.0;
  std::vector<double> acc, vel, disp;
  bool empty() const { return acc.empty(); }
  double acc_at(double t) const {
    const Interval i = interval(t);
    if (!i.inside) return 0.0;
    return acc[i.k] + i.slope * i.s;
  }
  double vel_at(double t) const {
    const Interval i = interval(t);
    if (!i.inside) return i.before ? 0.0 : vel.back();
    return vel[i.k] + acc[i.k] * i.s + 0.5 * i.slope * i.s * i.s;
  }
  double disp_at(double t) const {
    const Interval i = interval(t);
    if (!i.inside) return i.before ? 0.0 : disp.back();
    return disp[i.k] + vel[i.k] * i.s + 0.5 * acc[i.k] * i.s * i.s + i.slope * i.s * i.s * i.s / 6.0;
  }

 private:
  struct Interval {
    bool inside = false, before = true;
    std::size_t k = 0;
    double s = 0.0, slope = 0.0;  // time since sample k [s], da/dt in the interval [m/s³]
  };
  Interval interval(double t) const {
    Interval i;
    if (acc.empty() || dt <= 0.0 || t < 0.0) return i;
    i.before = false;
    const auto k = static_cast<std::size_t>(t / dt);
    if (k + 1 >= acc.size()) return i;
    i.inside = true;
    i.k = k;
    i.s = t - static_cast<double>(k) * dt;
    i.slope = (acc[k + 1] - acc[k]) / dt;
    return i;
  }
};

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
