// Structure-of-arrays state of discs, pore-springs (bonds) and element contacts (paper §2).
#pragma once
#include <cstdint>
#include <vector>

namespace mdem::solver {

// Position, velocity and size of a disc in one 48-byte record: a pair's force evaluation
// reads two cache lines instead of twelve arrays, and the integrator updates it in place.
struct Kinematics {
  double x, z;      // position [m]
  double vx, vz;    // velocity [m/s] (integer time levels, velocity Verlet)
  double omega;     // angular velocity [rad/s, counter-clockwise]
  double radius;    // [m]
};

// The result of one pair (its pore-spring and element spring together) for the gather: force
// on i (j gets −f), the tangential force f_s and f_s·g/2, so that each disc's moment is
// r·f_s + f_s·g/2 = ℓ·f_s (laws/relative_motion.hpp). Computed in double, kept in float (16
// bytes, not 32): rounding by at most 6·10⁻⁸ of the pair's force, the same value for both discs,
// so action and reaction stay equal and opposite; the sums per disc are in double.
struct PairForce {
  float fx, fz, fs, fm;
};

// One index per disc, SI units; 107 bytes per disc. Initial positions are not kept (the run
// file has them; the simulation keeps the supports' and its reference discs').
struct Discs {
  std::vector<Kinematics> kin;            // x, z, vx, vz, omega, radius
  std::vector<double> phi;                // rotation [rad, counter-clockwise]
  std::vector<double> fx, fz, moment;     // resultant force [N] and moment [N·m] on the disc
  std::vector<double> mass, inv_inertia;  // inertia = m r²/2; inverse 0 for supports (see inverse_mass)
  std::vector<float> x_ref, z_ref;        // position at the last neighbour rebuild (skin test; µm is plenty)
  std::vector<uint16_t> division;
  std::vector<uint8_t> support;           // 0 free, g > 0 support group g (prescribed motion)

  std::size_t size() const { return kin.size(); }
};

// Values written to run.h5 (bond_state); keep them stable.
enum class BondState : uint8_t { intact = 0, cracked_tension = 1, cracked_shear = 2 };

// Pore-springs created at t = 0 (eq. 3–5); never added or removed afterwards, numbered in (i, j)
// order. Their discs, parameters and forces are those of their pair in the Verlet list (the
// pair flagged Contacts::kBonded), which holds every bond.
struct Bonds {
  std::vector<double> rest_length;        // L_ij [m]
  std::vector<double> shear_force;        // tangential spring force, local frame [N]
  std::vector<uint8_t> state;             // BondState
  std::vector<double> softening;          // ξ ∈ [0, 1] of the softening branch (laws/pore_spring.hpp)
  std::vector<double> crush;              // c ≥ 0 [m], permanent shortening by crushing (laws/pore_spring.hpp)
  std::vector<double> bar_plastic;        // plastic strain ε_p of the bar beside the spring (laws/steel_bar.hpp)
  std::vector<double> bar_shear;          // its dowel force [N]
  std::vector<uint8_t> bar_ruptured;      // 1 once that bar has ruptured

  std::size_t size() const { return rest_length.size(); }
};

// The Verlet list: every pair that carries a pore-spring plus every pair closer than
// r_i + r_j + skin, sorted by (i, j) and stored by i (CSR: disc i's pairs (i, j > i) are
// first[i] … first[i+1] − 1). One pass evaluates a pair's pore-spring (if any) and its element
// spring (while the discs overlap) from one read of the two discs, and writes one result.
// Bonds are numbered in (i, j) order and never leave the list, so the bonded pairs of disc i
// are bonds bond_first[i], bond_first[i] + 1, … in list order: a flag per pair names them.
struct Contacts {
  static constexpr uint16_t kBonded = 0x8000;  // in params: the pair carries the next bond
  std::vector<int32_t> first;             // [N + 1]
  std::vector<int32_t> bond_first;        // [N + 1], fixed at t = 0
  std::vector<int32_t> j;
  std::vector<double> shear_force;        // element-spring tangential history, kept across rebuilds by (i, j)
  std::vector<uint16_t> params;           // pair-table row | kBonded
  std::vector<PairForce> force;           // this step's results; dead between steps

  std::size_t size() const { return j.size(); }
  bool bonded(std::size_t q) const { return (params[q] & kBonded) != 0; }
  uint16_t row(std::size_t q) const { return static_cast<uint16_t>(params[q] & ~kBonded); }
  // f(pair q, i, j) for every pair, in (i, j) order.
  template <typename F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i + 1 < first.size(); ++i)
      for (int32_t q = first[i]; q < first[i + 1]; ++q) f(q, static_cast<int32_t>(i), j[static_cast<std::size_t>(q)]);
  }
  // f(pair q, i, j, bond) for every bond, in bond order.
  template <typename F>
  void for_each_bond(F&& f) const {
    for (std::size_t i = 0; i + 1 < first.size(); ++i) {
      int32_t bond = bond_first[i];
      for (int32_t q = first[i]; q < first[i + 1]; ++q)
        if (bonded(static_cast<std::size_t>(q))) f(q, static_cast<int32_t>(i), j[static_cast<std::size_t>(q)], bond++);
    }
  }
};

// For each disc, the Verlet pairs in which it is the j, in pair order (CSR). The gather sums
// these, then the disc's own pairs (Contacts::first): in pair order either way, so the forces
// are bit-identical for any thread count.
struct Incidence {
  std::vector<int32_t> offset;            // [N + 1]
  std::vector<int32_t> pair;
};

// 1/m from 1/I = 2/(m r²): two multiplications instead of 8 bytes per disc; 0 for supports.
inline double inverse_mass(const Kinematics& k, double inv_inertia) { return 0.5 * k.radius * k.radius * inv_inertia; }

// Whether the element spring of a pair acts: the discs overlap (the pair loop's test).
inline bool overlapping(const Kinematics& a, const Kinematics& b) {
  const double dx = b.x - a.x, dz = b.z - a.z, reach = a.radius + b.radius;
  return dx * dx + dz * dz < reach * reach;
}

}  // namespace mdem::solver
