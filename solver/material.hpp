// Micro-parameters of one division (paper §2(1), eq. 3–7), SI units.
#pragma once
#include <numbers>
#include <string>

namespace mdem::solver {

struct Material {
  double density = 2400.0;          // bulk density ρ of the medium [kg/m3]
  double packing_fraction = 0.9069; // φ: discs get density ρ/φ so the assembly weighs ρ·t per area
  double kn_contact = 0.0;          // element (contact) normal stiffness k_n,e [N/m]
  double ks_contact = 0.0;          // element tangential stiffness k_s,e [N/m]
  double kn_pore = 0.0;             // pore-spring normal stiffness k_n,p [N/m]
  double ks_pore = 0.0;             // pore-spring tangential stiffness k_s,p [N/m]
  double alpha = 1.05;              // bonding range, eq. 3: bond when (r_i + r_j)·α > D_ij,0
  double beta = 1.0005;             // critical strain, eq. 6: break when D_ij > β·L_ij
  double cohesion = 0.0;            // C of eq. 7 [N]
  // u_f: stretch at which a softening pore-spring is fully separated [m]; 0: the paper's one-step
  // break. Set from the fracture energy G_f by the calibration (solver/laws/pore_spring.hpp).
  double softening_opening = 0.0;
  // Pre-peak non-linearity in compression (laws/pore_spring.hpp, pore_spring_compression): the
  // spring strain ε_p at which a compressed pore-spring's force peaks, on Sargin's curve with
  // shape k (EC2 eq. 3.14 written for one spring); 0: linear in compression (the paper's law).
  // Set by the calibration from the mix's strain at peak ε_c1.
  double compression_peak_strain = 0.0;
  double compression_shape = 2.0;  // k > 1 of that curve: its initial tangent over its secant at the peak
  double pore_friction = 0.5;       // μ of eq. 7, also friction of cracked pore-springs
  double contact_friction = 0.5;    // μ_c: Coulomb limit of element springs |F_t| ≤ μ_c·F_n
  double dashpot_ratio = 0.0;       // relative-velocity dashpots as a fraction of critical, per spring
  // Reinforcement through the discs of this division (laws/steel_bar.hpp): the steel area per
  // bar line in the slice [m²] (0: plain concrete) and its grade.
  double bar_area = 0.0;
  double bar_inertia = 0.0;          // I_s of those bars about their own axes [m⁴] (the dowel, laws/steel_bar.hpp)
  double bar_modulus = 200e9;        // E_s [Pa]
  double bar_yield = 500e6;          // f_y [Pa]
  double bar_hardening = 0.0;        // E_h [Pa], slope from (ε_y, f_y) to (ε_u, f_u)
  double bar_rupture_strain = 0.05;  // ε_u
  // A rigid cap (the deck a structure carries): its own springs never break, and a pair of a cap
  // disc with a disc of another division takes that division's material, as a support does
  // (pair_params.hpp), so the joint to the cap is the member's own and a bar anchors in the cap.
  bool cap = false;
};

// A disc's own mass: density ρ/φ over its volume π·r²·t, so that the discs of a packing carry the
// medium's mass per area ρ·t. The simulation and every input that spreads a mass over discs
// (the deck's cap, app/scenario.cpp) take it from here.
inline double disc_mass(const Material& m, double radius, double thickness) {
  return m.density / m.packing_fraction * std::numbers::pi * radius * radius * thickness;
}

}  // namespace mdem::solver
