// Parameter table per division pair (see pair_params.hpp).
#include "solver/pair_params.hpp"

#include <algorithm>

namespace mdem::solver {
namespace {

double series(double a, double b) { return (a + b) > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

}  // namespace

PairTable make_pair_table(const std::vector<Material>& materials, const std::vector<Joint>& joints,
                          const std::vector<bool>& support_division) {
  auto is_support = [&](int k) { return static_cast<std::size_t>(k) < support_division.size() && support_division[k]; };
  PairTable table;
  const int d = static_cast<int>(materials.size());
  table.divisions = d;
  table.rows.resize(static_cast<std::size_t>(d * d));
  for (int a = 0; a < d; ++a) {
    for (int b = 0; b < d; ++b) {
      // A support pairs with the other side's material; two supports never interact.
      const Material& ma = is_support(a) && !is_support(b) ? materials[b] : materials[a];
      const Material& mb = is_support(b) && !is_support(a) ? materials[a] : materials[b];
      PairParams p{};
      p.kn_contact = a == b ? ma.kn_contact : series(ma.kn_contact, mb.kn_contact);
      p.ks_contact = a == b ? ma.ks_contact : series(ma.ks_contact, mb.ks_contact);
      p.contact_friction = std::min(ma.contact_friction, mb.contact_friction);
      p.kn_pore = std::min(ma.kn_pore, mb.kn_pore);
      p.ks_pore = std::min(ma.ks_pore, mb.ks_pore);
      p.beta = std::min(ma.beta, mb.beta);
      p.cohesion = std::min(ma.cohesion, mb.cohesion);
      p.pore_friction = std::min(ma.pore_friction, mb.pore_friction);
      p.dashpot_ratio = std::max(ma.dashpot_ratio, mb.dashpot_ratio);
      p.alpha = std::min(ma.alpha, mb.alpha);
      p.softening_opening = std::min(ma.softening_opening, mb.softening_opening);
      // The weaker in compression: the smaller peak strain (a linear material, 0, makes the pair linear).
      const bool a_weaker = ma.compression_peak_strain <= mb.compression_peak_strain;
      p.compression_peak_strain = a_weaker ? ma.compression_peak_strain : mb.compression_peak_strain;
      p.compression_shape = a_weaker ? ma.compression_shape : mb.compression_shape;
      // A bar runs between two discs of its own division (or into the ground that anchors it):
      // a joint between a bar's division and plain concrete has none (min of the areas). Between
      // two bar divisions (a stirrup hooked around a longitudinal bar) the thinner steel links
      // them: the pair takes its area and its law.
      const Material& mbar = ma.bar_area <= mb.bar_area ? ma : mb;
      p.bar_area = mbar.bar_area;
      p.bar_inertia = p.bar_area > 0.0 ? mbar.bar_inertia : 0.0;
      p.bar_modulus = mbar.bar_modulus; p.bar_yield = mbar.bar_yield; p.bar_hardening = mbar.bar_hardening;
      p.bar_rupture_strain = mbar.bar_rupture_strain;
      p.bonded = a == b;
      table.rows[static_cast<std::size_t>(a * d + b)] = p;
    }
  }
  for (const Joint& j : joints) {
    if (j.a < 0 || j.b < 0 || j.a >= d || j.b >= d) continue;
    const bool bonded = j.kind == JointKind::bonded;
    table.rows[static_cast<std::size_t>(j.a * d + j.b)].bonded = bonded;
    table.rows[static_cast<std::size_t>(j.b * d + j.a)].bonded = bonded;
  }
  return table;
}

}  // namespace mdem::solver
