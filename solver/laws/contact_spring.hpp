// Element (contact) springs: act while discs overlap; linear normal spring, tangential
// spring with Coulomb slip |F_t| ≤ μ_c·F_n (paper §2(4), Cundall's DEM).
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/pair_params.hpp"

namespace mdem::solver::laws {

struct ContactResult {
  double compression;  // N, ≥ 0
  double shear;        // new tangential force [N]
  bool touching;
};

inline ContactResult contact_spring(const PairParams& p, double overlap, double shear, double shear_increment) {
  if (overlap <= 0.0) return {0.0, 0.0, false};  // apart: history is reset
  const double fn = p.kn_contact * overlap;
  const double limit = p.contact_friction * fn;
  double fs = shear + shear_increment;
  if (std::abs(fs) > limit) fs = std::copysign(limit, fs);
  return {fn, fs, true};
}

}  // namespace mdem::solver::laws
