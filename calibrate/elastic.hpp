// Spring constants from wave velocities (paper §3a): V_p, V_s from E, ν, ρ; composite normal
// and tangential stiffness of a bond network with those wave speeds; split into element and
// pore-spring parts. The derivation and its equations are in docs/calibration.md.
#pragma once
#include <cstdint>
#include <string>

#include "solver/assembly.hpp"
#include "solver/material.hpp"

namespace mdem::calibrate {

// Which 2D continuum the disc model stands for. Plane stress (default): a slice of thickness t
// with free faces, so a uniaxial virtual test measures E itself; ν ≤ 1/3. Plane strain: a slice
// of a long body, V_p is the bulk P-wave speed; a uniaxial virtual test measures the plane
// strain modulus E/(1 − ν²) and ν/(1 − ν); ν ≤ 1/4.
enum class PlaneMode : uint8_t { plane_stress, plane_strain };

const char* plane_mode_name(PlaneMode m);

struct WaveSpeeds {
  double vp = 0.0;  // P-wave speed of the 2D continuum [m/s]
  double vs = 0.0;  // S-wave speed [m/s]
};

// Plane stress: V_p² = E/(ρ(1 − ν²)); plane strain: V_p² = E(1 − ν)/(ρ(1 + ν)(1 − 2ν));
// both V_s² = E/(2ρ(1 + ν)).
WaveSpeeds wave_speeds(double youngs_modulus, double poisson_ratio, double density, PlaneMode mode);

// Bond density S = Σ_b L_b² / A of a bond network [-] (A: area the bonds fill). It sets the
// network's elastic constants: λ·t = S(kn − ks)/8, μ·t = S(kn + ks)/8 (isotropic network,
// affine strain). The triangular lattice of touching discs has S = 2√3.
inline constexpr double kLatticeBondDensity = 3.4641016151377544;  // 2√3
inline constexpr double kLatticePackingFraction = 0.9068996821171089;  // π/(2√3)

// Σ L² / A over the pore-springs a division would get at bonding range alpha (eq. 3), and over
// the pairs that touch (where element springs act at once), counting only pairs whose midpoint
// lies inside the window [x0, x1] × [z0, z1] (away from the edges).
struct BondDensity {
  double bonds = 0.0;     // S of the pore-springs
  double touching = 0.0;  // S of the touching pairs (D ≤ (r_i + r_j)(1 + 1e-6))
  // What a small-amplitude wave sees when the pore share is w: pore-springs on every bond, and
  // element springs on the touching pairs, which act in compression only, half of each cycle:
  // S_eff = w·S_bonds + (1 − w)/2·S_touching (docs/calibration.md).
  double effective(double pore_share) const { return pore_share * bonds + 0.5 * (1.0 - pore_share) * touching; }
};
BondDensity bond_density(const solver::Assembly& a, int32_t division, double alpha, double x0, double z0, double x1,
                         double z1);

struct CompositeStiffness {
  double kn = 0.0;  // composite normal stiffness of one bond, whole thickness [N/m]
  double ks = 0.0;  // composite tangential stiffness [N/m]
};

// kn = (4/S)·ρt·(V_p² − V_s²), ks = (4/S)·ρt·(3V_s² − V_p²): the network with these springs
// carries both waves at the given speeds. ks < 0 (ν above 1/3, or 1/4 in plane strain) cannot
// be built from springs and throws std::invalid_argument.
CompositeStiffness composite_stiffness(const WaveSpeeds& w, double density, double thickness,
                                       double bond_density = kLatticeBondDensity);

// The 2D elastic constants of a network of springs kn, ks (inverse of composite_stiffness):
// E·t = S·kn(kn + ks)/(3kn + ks), ν = (kn − ks)/(3kn + ks) (the uniaxial values of the 2D sheet).
struct SheetElasticity {
  double youngs_modulus = 0.0;  // [Pa]
  double poisson_ratio = 0.0;
};
SheetElasticity network_elasticity(double kn, double ks, double thickness, double bond_density = kLatticeBondDensity);

// What a uniaxial virtual test on a 2D sheet measures, converted to the 3D E and ν of the mode:
// plane stress: unchanged; plane strain: ν = ν'/(1 + ν'), E = E'·(1 − ν²).
SheetElasticity from_sheet(const SheetElasticity& sheet, PlaneMode mode);
SheetElasticity to_sheet(const SheetElasticity& e, PlaneMode mode);

// Elastic data and strength-ish parameters → micro-parameters, without a fit. The defaults of
// the model and strength fields are those `mdem calibrate` found for C30 on the default specimen
// (100 mm × 200 mm, 5–10 mm gravel; materials/c30.material.yaml): a starting point, not a
// calibration. For another mix, β − 1 ≈ 1.65·f_t/E keeps f_t roughly; κ sets f'c/f_t.
struct ElasticInput {
  double youngs_modulus = 0.0;       // E [Pa]
  double poisson_ratio = 0.2;        // ν
  double density = 2400.0;           // ρ [kg/m3]
  double thickness = 0.1;            // t [m]
  double mean_diameter = 0.0075;     // d [m]: sets the cohesion force from cohesion_ratio
  double packing_fraction = 0.9069;  // φ: discs get ρ/φ, so the mass per area stays ρ·t
  PlaneMode plane = PlaneMode::plane_stress;
  // Bond densities of the packing at `alpha` (bond_density()): of the pore-springs and of the
  // touching pairs (< 0: the same, as in a lattice of touching discs, S = 2√3 for α < √3).
  double bond_density = kLatticeBondDensity;
  double touching_density = -1.0;
  // Split of the composite stiffness (docs/calibration.md, "Element and pore-spring parts"):
  // an intact bond of touching discs under compression has k = k_pore + k_contact; the pore
  // share is w = k_pore / k, the same in both directions. The composite springs follow from the
  // wave speeds at S_eff = BondDensity{bond_density, touching_density}.effective(w).
  double pore_share = 0.8;
  double stiffness_scale = 1.0;  // multiplies every spring (the virtual test's E correction)
  double shear_ratio = 0.0;      // ks/kn of both parts; 0: from the wave speeds (composite_stiffness)
  // Strength: β = 1 + strain_limit; C = cohesion_ratio · k_n,pore · strain_limit · d, i.e. the
  // cohesion as a multiple of the tensile break force of a bond of length d.
  double strain_limit = 1.45e-4;  // β − 1 of eq. 6
  double cohesion_ratio = 3.2;    // C / (k_n,p (β − 1) d)
  double alpha = 1.5;             // bonding range of eq. 3
  // Fracture energy G_f [J/m²] (0: the paper's one-step break) and the crack-band factor a on
  // it: u_f = a·π·G_f·t / (S·k_n,p·(β − 1)) (docs/calibration.md, "Fracture energy"), so that a
  // straight crack through a network of bond density S releases a·G_f per unit area.
  double fracture_energy = 0.0;
  double crack_factor = 1.0;
  // ε_ref = f_t/E of the mix: u_f uses it in place of β − 1 (0: β − 1), see softening_opening.
  double crack_strain = 0.0;
  double pore_friction = 0.5;     // μ of eq. 7
  double contact_friction = 0.5;  // μ_c of element springs
  double dashpot_ratio = 0.5;     // dashpots on every spring, fraction of critical
};

// The derived micro-parameters; what was derived is also returned as text (one line per value,
// MercuryDPM-style), for logs and docs.
solver::Material material_from_elastic(const ElasticInput& in, std::string* log = nullptr);

// The full-separation stretch u_f of a pore-spring (Material::softening_opening) that makes a
// straight crack through a network of pore-spring bond density S release crack_factor·G_f per
// unit area: a spring of length L is cut by a crack of length ℓ with probability ℓ·L·|cos θ|/A,
// so springs that each release W = π·G_f·t·L/(2S) release G_f·t·ℓ on average (⟨|cos θ|⟩ = 2/π,
// S = ΣL²/A); W = ½·k_n,p·(β − 1)·L·u_f gives u_f, the same for every L (crack band).
// The crack factor stands for what a straight cut leaves out: cracks meander and a process zone
// of partly softened springs surrounds them, wider when the springs are more ductile (u_f/u₀
// larger). Measured on the virtual tension test, the work of fracture follows u_f itself rather
// than W (C30: ×1.7 when β − 1 fell from 8.8e-5 to 5.5e-5 and u_f rose by as much at a fixed
// factor; C50: ×2.3 for u_f ×2.6), so with reference_strain > 0 the strain in the relation is that
// fixed reference (the mix's f_t/E) instead of β − 1: u_f = a·π·G_f·t/(S·k_n,p·ε_ref), which does
// not move when the strength fit moves β, and a tuned at one β holds at another
// (docs/calibration.md, "Fracture energy").
double softening_opening(double fracture_energy, double crack_factor, double thickness, double bond_density,
                         double kn_pore, double strain_limit, double reference_strain = 0.0);

// The cohesion ratio of a material: C / (k_n,p (β − 1) d).
double cohesion_ratio(const solver::Material& m, double mean_diameter);

}  // namespace mdem::calibrate
