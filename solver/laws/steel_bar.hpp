// Reinforcing bar law (docs/method.md, "Reinforcement"): the axial force of the steel bars that run
// through a chain of rebar discs, in parallel with the concrete pore-spring between two of them.
// A rebar disc is concrete with a bar inside it: the pore-spring between two rebar discs is the
// host concrete's (it cracks as concrete does), and the bar adds F = A_s·σ(ε) along the line of
// centres, ε = (D − L)/L. σ(ε) is bilinear with kinematic hardening (Menegotto–Pinto's limit
// without the curved transition, OpenSees' Steel01): elastic at E_s up to ±f_y, then hardening
// at E_h = (f_u − f_y)/(ε_u − f_y/E_s) along the bounds σ = ±f_y + E_h·(ε ∓ ε_y), elastic
// unloading at E_s from any point; the bar ruptures (carries nothing from then on) when its
// strain reaches ε_u, which is f_u on the monotonic curve. The same in compression (the ties hold
// the bars against buckling between two discs). Across the line of centres the bar is a dowel: a
// tangential spring of the stiffness of a fixed-ended beam of the link's length,
// k_d = 12·E_s·I_s/L³ (I_s: the bars' second moment of area), bounded by the bars' plastic shear
// A_s·f_y/√3 (von Mises). Without it a chain of rebar discs whose concrete has cracked around it
// is a pin-jointed strut, which buckles under the least compression.
//
// History: the plastic strain ε_p (σ = E_s·(ε − ε_p)), the dowel force and whether the bar has
// ruptured. The force
// pass calls bar_spring_force(); every output that reports a bond's force or energy calls
// bar_spring() or bar_stored_energy() (solver/simulation.cpp).
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/laws/dashpot.hpp"
#include "solver/pair_params.hpp"

namespace mdem::solver::laws {

struct BarResult {
  double normal;   // A_s·σ [N], tension positive (pulls the discs together)
  double shear;    // dowel force [N], local frame as the pore-spring's
  double plastic;  // ε_p after this step
  bool ruptured;   // after this step
};

// Dowel stiffness of the bar across a link of rest length L: 12·E_s·I_s/L³ [N/m].
inline double bar_dowel_stiffness(const PairParams& p, double rest) {
  return p.bar_area > 0.0 ? 12.0 * p.bar_modulus * p.bar_inertia / (rest * rest * rest) : 0.0;
}

// Stress of the bar at total strain `strain` given its plastic strain; returns σ and the new ε_p.
// The return map of a bilinear kinematic-hardening bar: trial σ = E(ε − ε_p), clipped to the
// hardening bounds ±f_y + E_h·(ε ∓ ε_y).
// shear, slip: the dowel force before this step and the tangential slip of this step [m].
inline BarResult bar_spring(const PairParams& p, double distance, double rest, double shear, double slip, double plastic,
                            bool ruptured) {
  if (ruptured || p.bar_area <= 0.0) return {0.0, 0.0, plastic, ruptured};
  const double strain = (distance - rest) / rest;
  if (std::abs(strain) >= p.bar_rupture_strain) return {0.0, 0.0, plastic, true};
  const double dowel = std::clamp(shear + bar_dowel_stiffness(p, rest) * slip, -p.bar_area * p.bar_yield / std::sqrt(3.0),
                                  p.bar_area * p.bar_yield / std::sqrt(3.0));
  const double e = p.bar_modulus, fy = p.bar_yield, eh = p.bar_hardening;
  const double eps_y = fy / e;
  double sigma = e * (strain - plastic);
  const double upper = fy + eh * (strain - eps_y), lower = -fy + eh * (strain + eps_y);
  if (sigma > upper) sigma = upper;
  else if (sigma < lower) sigma = lower;
  return {p.bar_area * sigma, dowel, strain - sigma / e, false};
}

// Axial stiffness of the bar between two discs at rest length L: E_s·A_s/L [N/m].
inline double bar_stiffness(const PairParams& p, double rest) { return p.bar_area > 0.0 ? p.bar_modulus * p.bar_area / rest : 0.0; }

// Elastic energy the bar holds: F²·L/(2·E_s·A_s) along it, V²/(2·k_d) across.
inline double bar_stored_energy(const PairParams& p, double rest, double normal, double shear) {
  const double k = bar_stiffness(p, rest), kd = bar_dowel_stiffness(p, rest);
  return (k > 0.0 ? 0.5 * normal * normal / k : 0.0) + (kd > 0.0 ? 0.5 * shear * shear / kd : 0.0);
}

// What the bar applies this step: bar_spring() plus its dashpots (the pair's dashpot ratio on the
// bar's axial and dowel stiffness) while it is intact. vn, vt: relative normal and tangential
// velocity; mred: reduced mass (0 without dashpots); h: Δt.
struct BarForce {
  double normal, shear;  // N, dashpots included
  BarResult spring;
};
inline BarForce bar_spring_force(const PairParams& p, double distance, double vn, double vt, double mred, double h,
                                 double rest, double shear, double plastic, bool ruptured) {
  const BarResult r = bar_spring(p, distance, rest, shear, vt * h, plastic, ruptured);
  double fn = r.normal, fs = r.shear;
  if (!r.ruptured && p.dashpot_ratio > 0.0 && mred > 0.0) {
    fn += dashpot(p.dashpot_ratio, mred, bar_stiffness(p, rest), vn);
    fs += dashpot(p.dashpot_ratio, mred, bar_dowel_stiffness(p, rest), vt);
  }
  return {fn, fs, r};
}

}  // namespace mdem::solver::laws
