// Pore-spring law of paper eq. 6–7: tension break at D > β·L, Coulomb shear break at
// τ_c = C + μ·F_n; a cracked spring (state 2) acts only in compression, with friction.
#pragma once
#include <algorithm>
#include <cmath>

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
  const double limit = p.pore_friction * (-normal);
  double fs = shear + shear_increment;
  if (std::abs(fs) > limit) fs = std::copysign(limit, fs);
  return {normal, fs, state};
}

}  // namespace mdem::solver::laws
