// The kinematics every pair law reads (paper §2(3)–(4)): unit normal from i to j, relative
// normal velocity and relative tangential velocity at the contact point, rotation included,
// v_t = (v_j − v_i)·t − ω_i r_i − ω_j r_j with t the normal turned by +90°.
#pragma once
#include <cmath>

#include "solver/state.hpp"

namespace mdem::solver::laws {

struct PairMotion {
  double dist;    // D_ij(t) [m]
  double nx, nz;  // unit normal from i to j
  double vn;      // relative normal velocity [m/s], positive when the discs separate
  double vt;      // relative tangential velocity [m/s], rotation included
};

// dx, dz: x_j − x_i, z_j − z_i; dist: their length (the caller has it already).
inline PairMotion relative_motion(const Kinematics& ki, const Kinematics& kj, double dx, double dz, double dist) {
  const double inv = 1.0 / dist;
  const double nx = dx * inv, nz = dz * inv;
  const double rvx = kj.vx - ki.vx, rvz = kj.vz - ki.vz;
  const double vn = rvx * nx + rvz * nz;
  const double vt = -rvx * nz + rvz * nx - ki.omega * ki.radius - kj.omega * kj.radius;
  return {dist, nx, nz, vn, vt};
}

}  // namespace mdem::solver::laws
