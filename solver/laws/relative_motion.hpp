// The kinematics every pair law reads (paper §2(3)–(4)): unit normal from i to j, relative
// normal velocity and relative tangential velocity at the contact point, rotation included.
// The contact point is the middle of the gap (or of the overlap) between the two rims, as in
// YADE's ScGeom: at ℓ_i = r_i + g/2 from i and ℓ_j = r_j + g/2 from j, g = D − r_i − r_j, so
// ℓ_i + ℓ_j = D. Then v_t = (v_j − v_i)·t − ω_i ℓ_i − ω_j ℓ_j with t the normal turned by +90°,
// and the tangential force f_s puts the moments ℓ_i·f_s on i and ℓ_j·f_s on j (the gather,
// solver/simulation.cpp): a pair that turns rigidly strains nothing, and the pair's moments
// balance the couple of its forces, so angular momentum is conserved. The paper does not say
// where the arm ends; with the rims (ℓ = r) a pore-spring across a gap (eq. 3 bonds up to
// α·(r_i + r_j), α = 1.5 in the calibrated random packings) resists rigid rotation and creates
// torque (tests/solver/test_rigid_rotation.cpp).
#pragma once
#include <cmath>

#include "solver/state.hpp"

namespace mdem::solver::laws {

struct PairMotion {
  double dist;    // D_ij(t) [m]
  double nx, nz;  // unit normal from i to j
  double vn;      // relative normal velocity [m/s], positive when the discs separate
  double vt;      // relative tangential velocity at the contact point [m/s], rotation included
  double half_gap = 0.0;  // g/2 = (D − r_i − r_j)/2 [m]: the arms are r_i + g/2 and r_j + g/2
};

// dx, dz: x_j − x_i, z_j − z_i; dist: their length (the caller has it already).
inline PairMotion relative_motion(const Kinematics& ki, const Kinematics& kj, double dx, double dz, double dist) {
  const double inv = 1.0 / dist;
  const double nx = dx * inv, nz = dz * inv;
  const double rvx = kj.vx - ki.vx, rvz = kj.vz - ki.vz;
  const double vn = rvx * nx + rvz * nz;
  const double half_gap = 0.5 * (dist - ki.radius - kj.radius);
  const double vt = -rvx * nz + rvz * nx - ki.omega * (ki.radius + half_gap) - kj.omega * (kj.radius + half_gap);
  return {dist, nx, nz, vn, vt, half_gap};
}

}  // namespace mdem::solver::laws
