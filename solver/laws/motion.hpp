// Equations of motion (paper eq. 1–2 with the loads of eq. 8–9), integrated by velocity Verlet
// (the central-difference scheme in its staggered form): a half kick, a drift, the forces, a
// half kick. Mass-proportional damping C_i = c·m_i, D_i = c·I_i with c = 2ζω: explicit in the
// first half kick, semi-implicit in the second, so it never overshoots.
#pragma once
#include <numbers>

namespace mdem::solver::laws {

// c = 2ζ·ω [1/s] of the mass-proportional damping, ω = 2π·frequency: a mode of that frequency
// decays with damping ratio ζ (tests/solver/test_damping.cpp).
inline double mass_damping_rate(double ratio, double frequency) {
  return 2.0 * ratio * 2.0 * std::numbers::pi * frequency;
}

// The first half kick of one velocity component: v + ½h·(F/m − c·v).
inline double first_half_kick(double v, double force, double inv_mass, double c, double h) {
  return v + 0.5 * h * (force * inv_mass - c * v);
}

// The factor of the second half kick, 1 / (1 + ½h·c).
inline double second_kick_shrink(double c, double h) { return 1.0 / (1.0 + 0.5 * h * c); }

// The second half kick: (v + ½h·F/m) / (1 + ½h·c).
inline double second_half_kick(double v, double force, double inv_mass, double shrink, double h) {
  return (v + 0.5 * h * force * inv_mass) * shrink;
}

// Gravity g(t) [m/s²] (eq. 9), optionally ramped linearly from 0 over `ramp` seconds.
inline double gravity_at(double g, double ramp, double t) { return ramp > 0.0 && t < ramp ? g * t / ramp : g; }

}  // namespace mdem::solver::laws
