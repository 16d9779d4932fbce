// Structure-of-arrays state of discs, pore-springs (bonds) and element contacts (paper §2).
#pragma once
#include <cstdint>
#include <vector>

namespace mdem::solver {

// What a pair's force evaluation reads of each disc, packed in one 48-byte record so a
// pair costs two cache lines instead of twelve array reads. Refreshed after every drift.
struct Kinematics {
  double x, z, vx, vz, omega, radius;
};

// The result of one pair (its pore-spring and element spring together) for the gather: force
// on i (j gets −f) and the tangential force whose moment is r·f_s on both discs (24 bytes).
struct PairForce {
  double fx, fz, fs;
};

// One index per disc, SI units; ~190 bytes per disc with the packed kinematics.
struct Discs {
  std::vector<double> x, z, phi;          // position [m], rotation [rad, counter-clockwise]
  std::vector<double> vx, vz, omega;      // velocities (integer time levels, velocity Verlet)
  std::vector<double> fx, fz, moment;     // resultant force [N] and moment [N·m] on the disc
  std::vector<double> radius, mass, inv_mass, inv_inertia;  // inertia = m r²/2
  std::vector<Kinematics> packed;         // copy of x, z, vx, vz, omega, radius for the force loops
  std::vector<double> x0, z0;             // initial position (support motion, output)
  std::vector<double> x_ref, z_ref;       // position at the last neighbour rebuild (skin test)
  std::vector<int32_t> division;
  std::vector<int32_t> support;           // 0 free, g > 0 support group g (prescribed motion)

  std::size_t size() const { return x.size(); }
};

// Values written to run.h5 (bond_state); keep them stable.
enum class BondState : uint8_t { intact = 0, cracked_tension = 1, cracked_shear = 2 };

// Pore-springs created at t = 0 (eq. 3–5); never added or removed afterwards, sorted by (i, j).
// Their forces are evaluated with their pair of the Verlet list (Contacts::bond).
struct Bonds {
  std::vector<int32_t> i, j;              // i < j
  std::vector<double> rest_length;        // L_ij [m]
  std::vector<double> shear_force;        // tangential spring force, local frame [N]
  std::vector<uint8_t> state;             // BondState
  std::vector<uint16_t> params;           // index into the pair-parameter table

  std::size_t size() const { return i.size(); }
};

// The Verlet list: every pair that carries a pore-spring plus every pair closer than
// r_i + r_j + skin, sorted by (i, j). One pass evaluates a pair's pore-spring (if any) and its
// element spring (while the discs overlap) from one read of the two discs, and writes one result.
struct Contacts {
  std::vector<int32_t> i, j;
  std::vector<int32_t> bond;              // index into Bonds, or −1 for a pair without pore-spring
  std::vector<double> shear_force;        // element-spring tangential history, kept across rebuilds by (i, j)
  std::vector<uint16_t> params;
  std::vector<PairForce> force;
  std::vector<uint8_t> touching;          // element spring active (discs overlap) in the last pass

  std::size_t size() const { return i.size(); }
};

// For each disc, the Verlet pairs it belongs to, in a fixed order: CSR.
// entry = 2·pair + (1 if the disc is the pair's j). Summing in this order makes the
// forces bit-identical for any thread count.
struct Incidence {
  std::vector<int64_t> offset;            // [N + 1]
  std::vector<int32_t> entry;
};

}  // namespace mdem::solver
