// Pore-spring law of paper eq. 3–7: tension break at D > β·L (eq. 6), Coulomb shear break at
// τ_c = C + μ·F_n (eq. 7); a cracked spring (state 2) acts only in compression, its shear bounded
// by friction. pore_spring() is the spring and its criteria; pore_spring_force() adds the
// dashpots and their friction bound: the force the integrator applies. Both the force pass and
// every output that reports a pore-spring force call these (solver/simulation.cpp).
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/laws/dashpot.hpp"
#include "solver/laws/friction.hpp"
#include "solver/laws/relative_motion.hpp"
#include "solver/pair_params.hpp"
#include "solver/state.hpp"

namespace mdem::solver::laws {

struct PoreSpringResult {
  double normal;    // N, tension positive (pulls the discs together)
  double shear;     // new tangential spring force [N]
  BondState state;  // state after this step
};

// distance: D_ij(t); rest: L_ij; shear_increment: k_s,p·(tangential slip this step);
// shear: the force carried so far. Pure function: no globals, easy to test alone.
inline PoreSpringResult pore_spring(const PairParams& p, double distance, double rest,
                                    double shear, double shear_increment, BondState state) {
  const double stretch = distance - rest;
  if (state == BondState::intact) {
    const double normal = p.kn_pore * stretch;
    double fs = shear + shear_increment;
    if (distance > p.beta * rest) {  // eq. 6: tensile crack; both directions go to state 2
      return {0.0, 0.0, BondState::cracked_tension};
    }
    const double compression = -normal;
    const double tau_c = std::max(0.0, p.cohesion + p.pore_friction * compression);  // eq. 7
    if (std::abs(fs) > tau_c) {  // shear crack: the tangential force becomes τ_c
      fs = std::copysign(tau_c, fs);
      return {normal, fs, BondState::cracked_shear};
    }
    return {normal, fs, BondState::intact};
  }
  // State 2: compression only, shear limited by friction.
  if (stretch >= 0.0) return {0.0, 0.0, state};
  const double normal = p.kn_pore * stretch;
  return {normal, coulomb_clip(shear + shear_increment, p.pore_friction * (-normal)), state};
}

// What one pore-spring applies this step: its spring (pore_spring) plus the dashpots, which act
// while the spring is intact or a crack is closed; a cracked spring transmits at most its
// friction bound μ·F_n, dashpot included.
struct PoreSpringForce {
  double normal;   // N, tension positive, dashpot included
  double shear;    // N, dashpot included
  PoreSpringResult spring;  // the spring alone and its new state (the history to keep)
};

// m: the pair's motion; mred: its reduced mass [kg] (0 without dashpots); h: Δt [s].
inline PoreSpringForce pore_spring_force(const PairParams& p, const PairMotion& m, double mred, double h, double rest,
                                         double shear, BondState state) {
  const PoreSpringResult r = pore_spring(p, m.dist, rest, shear, p.ks_pore * m.vt * h, state);
  double fn = r.normal, fs = r.shear;
  if (p.dashpot_ratio > 0.0 && (r.state == BondState::intact || fn != 0.0)) {
    fn += dashpot(p.dashpot_ratio, mred, p.kn_pore, m.vn);
    fs += dashpot(p.dashpot_ratio, mred, p.ks_pore, m.vt);
    if (r.state != BondState::intact) fs = coulomb_clip(fs, p.pore_friction * (-r.normal));
  }
  return {fn, fs, r};
}

}  // namespace mdem::solver::laws
