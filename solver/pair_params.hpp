// Parameters per pair of divisions, computed once (as YADE's Ip2 does), not per pair of discs.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/assembly.hpp"
#include "solver/material.hpp"

namespace mdem::solver {

// 160 bytes; the table has D² rows, D = number of divisions (a handful).
struct PairParams {
  double kn_pore, ks_pore, kn_contact, ks_contact;
  double beta, cohesion, pore_friction, contact_friction;
  double dashpot_ratio;
  double alpha;  // bonding range of eq. 3 for this pair
  double softening_opening;  // u_f: stretch at full separation of a softening pore-spring [m] (laws/pore_spring.hpp)
  double compression_peak_strain, compression_shape;  // ε_p (0: linear) and k of the compressive curve
  // Steel bar in parallel with the pore-spring (laws/steel_bar.hpp); bar_area 0: none.
  double bar_area, bar_inertia, bar_modulus, bar_yield, bar_hardening, bar_rupture_strain;
  bool bonded;  // pore-springs may form across this pair (same division or a bonded joint)
};

struct PairTable {
  int divisions = 0;
  std::vector<PairParams> rows;  // rows[a·D + b], symmetric
  const PairParams& at(int a, int b) const { return rows[static_cast<std::size_t>(a * divisions + b)]; }
  uint16_t index(int a, int b) const { return static_cast<uint16_t>(a * divisions + b); }
};

// Same division: its own material. Different divisions: contacts combine the two element
// springs in series (each disc contributes half the gap); a bonded joint takes the weaker
// of the two materials' pore-spring parameters, one by one. A support division (ground,
// platens: prescribed, rigid) and a cap (Material::cap) take the material of the member they
// hold, so a rebar is anchored in the ground (and in the cap) with the rebar's strength and
// concrete with the concrete's.
PairTable make_pair_table(const std::vector<Material>& materials, const std::vector<Joint>& joints,
                          const std::vector<bool>& support_division = {});

}  // namespace mdem::solver
