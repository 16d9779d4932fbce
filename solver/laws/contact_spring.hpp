// Element (contact) springs (paper §2(4), Cundall's DEM): act while discs overlap; linear normal
// spring, tangential spring with Coulomb slip |F_t| ≤ μ_c·F_n, plus dashpots bounded by the same
// slip limit. contact_spring() is the spring, contact_force() what the integrator applies; the
// force pass and every output that reports a contact force call these.
#pragma once
#include <cmath>

#include "solver/laws/dashpot.hpp"
#include "solver/laws/friction.hpp"
#include "solver/laws/relative_motion.hpp"
#include "solver/pair_params.hpp"

namespace mdem::solver::laws {

struct ContactResult {
  double compression;  // N, ≥ 0
  double shear;        // new tangential force [N]
  bool touching;
};

// overlap: r_i + r_j − D_ij [m]; shear: the tangential force carried so far; shear_increment:
// k_s,e·(tangential slip this step).
inline ContactResult contact_spring(const PairParams& p, double overlap, double shear, double shear_increment) {
  if (overlap <= 0.0) return {0.0, 0.0, false};  // apart: history is reset
  const double fn = p.kn_contact * overlap;
  return {fn, coulomb_clip(shear + shear_increment, p.contact_friction * fn), true};
}

struct ContactForce {
  double normal;  // N, tension positive (so −compression), dashpot included
  double shear;   // N, dashpot included
  ContactResult spring;  // the spring alone (its shear is the history to keep)
};

// A sliding contact transmits at most μ_c·F_n, dashpot included (no viscous drag while slipping).
// m: the pair's motion; mred: reduced mass [kg] (0 without dashpots); h: Δt [s]; overlap as above.
inline ContactForce contact_force(const PairParams& p, const PairMotion& m, double mred, double h, double overlap,
                                  double shear) {
  const ContactResult r = contact_spring(p, overlap, shear, p.ks_contact * m.vt * h);
  double fn = -r.compression, fs = r.shear;
  if (p.dashpot_ratio > 0.0) {
    fn += dashpot(p.dashpot_ratio, mred, p.kn_contact, m.vn);
    fs += dashpot(p.dashpot_ratio, mred, p.ks_contact, m.vt);
    fs = coulomb_clip(fs, p.contact_friction * r.compression);
  }
  return {fn, fs, r};
}

}  // namespace mdem::solver::laws
