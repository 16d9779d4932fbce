// Wave speeds → spring constants (paper §3a); see docs/calibration.md for the derivation.
#include "calibrate/elastic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace mdem::calibrate {

const char* plane_mode_name(PlaneMode m) { return m == PlaneMode::plane_strain ? "plane_strain" : "plane_stress"; }

WaveSpeeds wave_speeds(double E, double nu, double rho, PlaneMode mode) {
  if (!(E > 0.0) || !(rho > 0.0) || !(nu > -1.0 && nu < 0.5))
    throw std::invalid_argument("wave_speeds: expected E > 0, ρ > 0 and −1 < ν < 0.5");
  WaveSpeeds w;
  w.vs = std::sqrt(E / (2.0 * rho * (1.0 + nu)));
  w.vp = mode == PlaneMode::plane_stress ? std::sqrt(E / (rho * (1.0 - nu * nu)))
                                         : std::sqrt(E * (1.0 - nu) / (rho * (1.0 + nu) * (1.0 - 2.0 * nu)));
  return w;
}

BondDensity bond_density(const solver::Assembly& a, int32_t division, double alpha, double x0, double z0, double x1,
                         double z1) {
  std::vector<std::size_t> members;
  double rmax = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.division[k] == division) {
      members.push_back(k);
      rmax = std::max(rmax, a.radius[k]);
    }
  if (members.empty() || !(x1 > x0) || !(z1 > z0)) return {};
  // Cell grid of side 2·α·r_max: every bond partner lies in the 3×3 block around a disc.
  const double cell = 2.0 * alpha * rmax;
  auto key = [](int64_t cx, int64_t cz) { return (cx << 32) ^ (cz & 0xffffffff); };
  std::unordered_map<int64_t, std::vector<std::size_t>> grid;
  for (std::size_t k : members)
    grid[key(static_cast<int64_t>(std::floor(a.x[k] / cell)), static_cast<int64_t>(std::floor(a.z[k] / cell)))]
        .push_back(k);
  double sum = 0.0, touch = 0.0;
  for (std::size_t i : members) {
    const auto cx = static_cast<int64_t>(std::floor(a.x[i] / cell)), cz = static_cast<int64_t>(std::floor(a.z[i] / cell));
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dz = -1; dz <= 1; ++dz) {
        const auto it = grid.find(key(cx + dx, cz + dz));
        if (it == grid.end()) continue;
        for (std::size_t j : it->second) {
          if (j <= i) continue;
          const double ex = a.x[j] - a.x[i], ez = a.z[j] - a.z[i];
          const double dist = std::sqrt(ex * ex + ez * ez);
          if (!((a.radius[i] + a.radius[j]) * alpha > dist)) continue;
          const double mx = 0.5 * (a.x[i] + a.x[j]), mz = 0.5 * (a.z[i] + a.z[j]);
          if (mx < x0 || mx > x1 || mz < z0 || mz > z1) continue;
          sum += dist * dist;
          if (dist <= (a.radius[i] + a.radius[j]) * (1.0 + 1e-6)) touch += dist * dist;
        }
      }
  }
  const double area = (x1 - x0) * (z1 - z0);
  return {sum / area, touch / area};
}

CompositeStiffness composite_stiffness(const WaveSpeeds& w, double rho, double t, double S) {
  if (!(S > 0.0)) throw std::invalid_argument("composite_stiffness: bond density must be positive");
  const double f = 4.0 / S * rho * t;
  CompositeStiffness k;
  k.kn = f * (w.vp * w.vp - w.vs * w.vs);
  k.ks = f * (3.0 * w.vs * w.vs - w.vp * w.vp);
  if (k.ks < -1e-12 * k.kn)
    throw std::invalid_argument(
        "composite_stiffness: V_p > √3·V_s (Poisson's ratio above 1/3 in plane stress, 1/4 in plane strain) "
        "needs a negative shear spring");
  k.ks = std::max(k.ks, 0.0);
  return k;
}

SheetElasticity network_elasticity(double kn, double ks, double t, double S) {
  SheetElasticity e;
  e.youngs_modulus = S * kn * (kn + ks) / (3.0 * kn + ks) / t;
  e.poisson_ratio = (kn - ks) / (3.0 * kn + ks);
  return e;
}

SheetElasticity from_sheet(const SheetElasticity& s, PlaneMode mode) {
  if (mode == PlaneMode::plane_stress) return s;
  SheetElasticity e;
  e.poisson_ratio = s.poisson_ratio / (1.0 + s.poisson_ratio);
  e.youngs_modulus = s.youngs_modulus * (1.0 - e.poisson_ratio * e.poisson_ratio);
  return e;
}

SheetElasticity to_sheet(const SheetElasticity& e, PlaneMode mode) {
  if (mode == PlaneMode::plane_stress) return e;
  SheetElasticity s;
  s.youngs_modulus = e.youngs_modulus / (1.0 - e.poisson_ratio * e.poisson_ratio);
  s.poisson_ratio = e.poisson_ratio / (1.0 - e.poisson_ratio);
  return s;
}

solver::Material material_from_elastic(const ElasticInput& in, std::string* log) {
  if (!(in.thickness > 0.0) || !(in.mean_diameter > 0.0) || !(in.packing_fraction > 0.0 && in.packing_fraction <= 1.0))
    throw std::invalid_argument("material_from_elastic: expected t > 0, d > 0 and 0 < φ ≤ 1");
  if (!(in.pore_share > 0.0 && in.pore_share <= 1.0))
    throw std::invalid_argument("material_from_elastic: pore_share must be in (0, 1]");
  const WaveSpeeds w = wave_speeds(in.youngs_modulus, in.poisson_ratio, in.density, in.plane);
  const double S = BondDensity{in.bond_density, in.touching_density < 0.0 ? in.bond_density : in.touching_density}
                       .effective(in.pore_share);
  CompositeStiffness k = composite_stiffness(w, in.density, in.thickness, S);
  if (in.shear_ratio > 0.0) k.ks = in.shear_ratio * k.kn;
  solver::Material m;
  m.density = in.density;
  m.packing_fraction = in.packing_fraction;
  const double s = in.stiffness_scale;
  m.kn_pore = s * in.pore_share * k.kn;
  m.ks_pore = s * in.pore_share * k.ks;
  m.kn_contact = s * (1.0 - in.pore_share) * k.kn;
  m.ks_contact = s * (1.0 - in.pore_share) * k.ks;
  m.alpha = in.alpha;
  m.beta = 1.0 + in.strain_limit;
  m.cohesion = in.cohesion_ratio * m.kn_pore * in.strain_limit * in.mean_diameter;
  m.pore_friction = in.pore_friction;
  m.contact_friction = in.contact_friction;
  m.dashpot_ratio = in.dashpot_ratio;
  m.softening_opening = softening_opening(in.fracture_energy, in.crack_factor, in.thickness, in.bond_density,
                                          m.kn_pore, in.strain_limit, in.crack_strain);
  if (log) {
    std::ostringstream o;
    if (in.shear_ratio > 0.0) o << "shear ratio ks/kn set to " << in.shear_ratio << " (refined by virtual tests)\n";
    o << "wave speeds (" << plane_mode_name(in.plane) << "): V_p = " << w.vp << " m/s, V_s = " << w.vs << " m/s\n"
      << "composite stiffness (S_eff = " << S << "): kn = " << k.kn << " N/m, ks = " << k.ks << " N/m\n"
      << "pore share w = " << in.pore_share << ", scale " << s << ": kn_pore = " << m.kn_pore
      << " N/m, ks_pore = " << m.ks_pore << " N/m, kn_contact = " << m.kn_contact
      << " N/m, ks_contact = " << m.ks_contact << " N/m\n"
      << "beta = " << m.beta << ", cohesion = " << m.cohesion << " N, alpha = " << m.alpha
      << ", disc density rho/phi = " << in.density / in.packing_fraction << " kg/m3\n";
    if (m.softening_opening > 0.0)
      o << "fracture energy " << in.fracture_energy << " J/m2 (crack factor " << in.crack_factor
        << "): softening_opening u_f = " << m.softening_opening << " m\n";
    *log = o.str();
  }
  return m;
}

double softening_opening(double fracture_energy, double crack_factor, double thickness, double bond_density,
                         double kn_pore, double strain_limit, double reference_strain) {
  if (!(fracture_energy > 0.0) || !(bond_density > 0.0) || !(kn_pore > 0.0) || !(strain_limit > 0.0)) return 0.0;
  const double relative = reference_strain > 0.0 ? strain_limit / reference_strain : 1.0;
  return crack_factor * relative * std::numbers::pi * fracture_energy * thickness /
         (bond_density * kn_pore * strain_limit);
}

double cohesion_ratio(const solver::Material& m, double d) {
  const double f = m.kn_pore * (m.beta - 1.0) * d;
  return f > 0.0 ? m.cohesion / f : 0.0;
}

}  // namespace mdem::calibrate
