// Pore-spring law of paper eq. 3–7 with a softening branch regularised by fracture energy
// (docs/method.md, "Softening pore-springs"). The onsets are the paper's: the tension
// criterion of eq. 6 (D > β·L) and the Coulomb criterion of eq. 7 (|F_s| > C + μ·F_n). Past an
// onset the spring does not break at once (the paper's one-step passage to state 2) but
// softens along a straight line, Hillerborg's fictitious crack applied to one spring (crack
// band, Bažant & Oh 1983): its tensile force falls from k_n,p·u₀ at the onset stretch
// u₀ = (β − 1)·L to 0 at the stretch u_f (PairParams::softening_opening), unloading towards the
// origin (secant, so closing a crack restores compression at full stiffness), and its cohesion
// falls in step. The spring then dissipates W_f = ½·k_n,p·u₀·u_f, which the calibration sets to
// G_f times the crack area the spring stands for (calibrate/elastic.hpp): u_f does not depend
// on L, so W_f ∝ L and a crack dissipates G_f per unit area whatever the disc size.
//
// One history variable per spring, the softening ξ ∈ [0, 1]: the envelope stretch is
// κ(ξ) = u₀ + ξ·(u_f − u₀), the remaining strength (1 − ξ). Tension drives ξ to the largest
// stretch reached; a Coulomb excess drives it by the slip beyond the cohesion, Δξ = Δs/s_f with
// s_f = 2·W_f/C (the cohesion alone then dissipates W_f; the tangential spring's elastic energy
// comes back as it unloads). At ξ = 1 the spring passes to
// state 2 (cracked), logged with the crack's mode: tension if the spring is open (stretched beyond the onset, D − L > u₀) as it
// separates, shear if it is closed (a crack opened by tension and finished by the shear branch
// while open is a tension crack). Compression only after that, its shear bounded by friction. A spring whose u_f ≤ u₀ (no softening_opening, or too long for its
// fracture energy: snap-back) breaks in one step exactly as the paper's law.
//
// In compression the spring is linear (the paper's) unless the material gives it a peak strain
// ε_p (PairParams::compression_peak_strain): then its force follows Sargin's curve, the shape of
// EC2 eq. 3.14 (EN 1992-1-1 §3.1.5), written for one spring of rest length L compressed by the
// strain e = −(D − L)/L, η = e/ε_p:
//   F = −k_n,p·L·(ε_p/k)·(k·η − η²)/(1 + (k − 2)·η)   for η ≤ 1,   F = −k_n,p·L·ε_p/k beyond,
// initial tangent k_n,p (the elastic stiffness is unchanged), tangent 0 at the peak force
// k_n,p·L·ε_p/k, then a plateau. What the curve adds is the micro-cracking that bends
// concrete's curve before the peak, so that the strain at peak, ε_c1, can be fitted (calibrate
// stage 6: docs/calibration.md, "Strain at peak").
//
// Crushing (physics version 6): the plateau is plastic. Compressed beyond the peak, the spring
// shortens for good: a second history value per spring, the crush c ≥ 0 [m], grows so that the
// strain measured from the shortened length, η = (−(D − L) − c)/(L·ε_p), never exceeds 1. Below
// the peak the curve is elastic (non-linear): unloading retraces it, shifted by c, so a crushed
// spring unloads at its initial tangent k_n,p from the plateau (concrete's unloading stiffness
// degrades with its plastic strain, Karsan & Jirsa 1969: not modelled), and carries
// nothing while −c < D − L < 0 (the crushed length has to be closed again before it bears load).
// Each metre of crush dissipates the plateau force k_n,p·L·ε_p/k (pore_spring_crushing_work);
// the spring stores only what the curve up to η holds (pore_spring_stored_energy). Tension and
// eq. 6–7's criteria are measured from the rest length L as before; in the gap the spring
// presses on nothing, so eq. 7's bound there is its cohesion alone. Crushing acts on intact
// springs and across closed cracks alike. (Until version 5 the plateau was elastic: a spring gave
// its plateau work back on unloading, and a crushed toe sprang back.)
//
// pore_spring() is the spring and its criteria; pore_spring_force() adds the dashpots and their
// friction bound: the force the integrator applies. pore_spring_fracture_work() is what a spring
// has dissipated by cracking, pore_spring_crushing_work() by crushing. The force pass and every
// output that reports a pore-spring force or energy call these (solver/simulation.cpp).
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/laws/dashpot.hpp"
#include "solver/laws/friction.hpp"
#include "solver/laws/relative_motion.hpp"
#include "solver/pair_params.hpp"
#include "solver/state.hpp"

namespace mdem::solver::laws {

struct PoreSpringResult {
  double normal;     // N, tension positive (pulls the discs together)
  double shear;      // new tangential spring force [N]
  BondState state;   // state after this step
  double softening;  // ξ after this step (1 once cracked)
  double crush;      // c after this step [m]: the spring's permanent shortening by crushing
};

// Onset stretch u₀ = (β − 1)·L and full-separation stretch u_f of a spring of rest length L;
// u_f ≤ u₀ means brittle (no softening branch).
inline double onset_stretch(const PairParams& p, double rest) { return (p.beta - 1.0) * rest; }
inline bool softens(const PairParams& p, double rest) { return p.softening_opening > onset_stretch(p, rest); }

// Normal force of a compressed spring (stretch = D − L < 0; negative, pushing the discs apart)
// of crush c: linear, or Sargin's curve when p.compression_peak_strain > 0 (see the top of this
// file), and the crush after it (it grows on the plateau). crushed_stretch() is the stretch the
// curve sees, the part of the compression beyond the crushed length (≤ 0; 0 in the gap).
inline double sargin(double k, double eta) { return (k * eta - eta * eta) / (1.0 + (k - 2.0) * eta); }
inline bool crushes(const PairParams& p, double rest) { return p.compression_peak_strain > 0.0 && rest > 0.0; }
inline double crushed_stretch(double stretch, double crush) { return std::min(stretch + crush, 0.0); }
struct Compression {
  double normal;  // N (≤ 0)
  double crush;   // c after it [m]
};
inline Compression pore_spring_compression(const PairParams& p, double stretch, double rest, double crush) {
  if (!crushes(p, rest)) return {p.kn_pore * stretch, crush};
  const double ep = p.compression_peak_strain, peak = rest * ep;
  crush = std::max(crush, -stretch - peak);  // beyond the peak: the plateau shortens the spring
  const double k = p.compression_shape;
  const double eta = -crushed_stretch(stretch, crush) / peak;  // ≤ 1
  return {-p.kn_pore * rest * (ep / k) * sargin(k, eta), crush};
}

// Force of the plateau, k_n,p·L·ε_p/k, and the work a spring has dissipated by crushing c metres
// along it (0 for a linear spring, which never crushes).
inline double pore_spring_crushing_force(const PairParams& p, double rest) {
  return crushes(p, rest) ? p.kn_pore * rest * p.compression_peak_strain / p.compression_shape : 0.0;
}
inline double pore_spring_crushing_work(const PairParams& p, double rest, double crush) {
  return pore_spring_crushing_force(p, rest) * crush;
}

// Work done compressing a spring along its curve from where it bears load to stretch < 0 (for a
// crushed spring pass crushed_stretch()): ∫|F| d|s|, in closed form (Sargin's curve is
// Aη + B − B/(1 + aη) with a = k − 2, A = −1/a, B = (k·a + 1)/a²). Beyond η = 1 it adds the
// plateau's work, which pore_spring() turns into crush before anyone asks.
inline double pore_spring_compression_energy(const PairParams& p, double stretch, double rest) {
  const double ep = p.compression_peak_strain;
  if (!crushes(p, rest)) return 0.5 * p.kn_pore * stretch * stretch;
  const double k = p.compression_shape, a = k - 2.0;
  const double eta = -stretch / (rest * ep), x = std::min(eta, 1.0);
  double integral;  // ∫₀ˣ sargin(k, η) dη
  if (std::abs(a) < 1e-3) {  // near k = 2 the closed form cancels: its series in a, to O(a³) ≈ 1e-9
    const double x2 = x * x, x3 = x2 * x, x4 = x3 * x;
    integral = x2 - x3 / 3.0 + a * (0.5 * x2 - 2.0 * x3 / 3.0 + 0.25 * x4) + a * a * (-x3 / 3.0 + 0.5 * x4 - 0.2 * x4 * x);
  } else {
    const double A = -1.0 / a, B = (k * a + 1.0) / (a * a);
    integral = 0.5 * A * x * x + B * x - B / a * std::log1p(a * x);
  }
  if (eta > 1.0) integral += eta - 1.0;  // the plateau, sargin = 1
  return p.kn_pore * rest * rest * ep * ep / k * integral;
}

// distance: D_ij(t); rest: L_ij; shear_increment: k_s,p·(tangential slip this step);
// shear, state, softening, crush: the spring's history. Pure function: no globals, easy to test alone.
// Kept out of line, as gcc 12 chose before crushing: inlined into the force pass it made the pier
// ~10% slower per step (the wall 2% faster), measured side by side on one core (session 12).
[[gnu::noinline]] inline PoreSpringResult pore_spring(const PairParams& p, double distance, double rest,
                                                      double shear, double shear_increment, BondState state,
                                                      double softening, double crush) {
  const double stretch = distance - rest;
  if (state != BondState::intact) {  // state 2: compression only, shear limited by friction
    if (stretch >= 0.0) return {0.0, 0.0, state, 1.0, crush};
    const Compression c = pore_spring_compression(p, stretch, rest, crush);
    return {c.normal, coulomb_clip(shear + shear_increment, p.pore_friction * (-c.normal)), state, 1.0, c.crush};
  }
  double fs = shear + shear_increment;
  if (!softens(p, rest)) {  // the paper's one-step break
    if (distance > p.beta * rest) return {0.0, 0.0, BondState::cracked_tension, 1.0, crush};  // eq. 6
    const Compression c = stretch < 0.0 ? pore_spring_compression(p, stretch, rest, crush) : Compression{p.kn_pore * stretch, crush};
    const double normal = c.normal;
    const double tau_c = std::max(0.0, p.cohesion + p.pore_friction * (-normal));                // eq. 7
    if (std::abs(fs) > tau_c) return {normal, std::copysign(tau_c, fs), BondState::cracked_shear, 1.0, c.crush};
    return {normal, fs, BondState::intact, 0.0, c.crush};
  }
  const double u0 = onset_stretch(p, rest), uf = p.softening_opening;
  double xi = softening;
  // Tension: eq. 6 is the onset; beyond the envelope the softening follows the stretch.
  if (stretch > u0 + xi * (uf - u0)) {
    xi = (stretch - u0) / (uf - u0);
    if (xi >= 1.0) return {0.0, 0.0, BondState::cracked_tension, 1.0, crush};
  }
  const Compression c = stretch < 0.0 ? pore_spring_compression(p, stretch, rest, crush) : Compression{p.kn_pore * stretch, crush};
  double normal = c.normal;
  if (xi > 0.0 && stretch > 0.0) normal *= u0 * (1.0 - xi) / (u0 + xi * (uf - u0));  // secant to the origin
  // Shear: eq. 7 with the cohesion that is left; the slip beyond it softens the spring.
  const double compression = -normal;  // eq. 7's F_n: tension lowers the bound
  double tau_c = std::max(0.0, (1.0 - xi) * p.cohesion + p.pore_friction * compression);
  if (std::abs(fs) > tau_c) {
    // The slip beyond the cohesion, Δs = (|F_trial| − τ_c(ξ_new))/k_s, softens by Δξ = Δs/s_f;
    // solved for Δξ: Δξ = excess/(s_f − C/k_s). A spring whose s_f ≤ C/k_s would snap back in
    // shear (W_f below the ½·C²/k_s it stores at the onset): it breaks at once.
    const double slip_to_separation = p.cohesion > 0.0 ? p.kn_pore * u0 * uf / p.cohesion : 0.0;  // s_f = 2·W_f/C
    const double softening_slip = p.ks_pore > 0.0 ? slip_to_separation - p.cohesion / p.ks_pore : 0.0;
    const double excess = p.ks_pore > 0.0 ? (std::abs(fs) - tau_c) / p.ks_pore : 0.0;
    xi = softening_slip > 0.0 ? xi + excess / softening_slip : 1.0;
    if (xi >= 1.0) {  // separated: a tension crack if it is open, a shear crack if it is closed
      if (stretch > u0) return {0.0, 0.0, BondState::cracked_tension, 1.0, c.crush};
      return {normal, std::copysign(std::max(0.0, p.pore_friction * compression), fs), BondState::cracked_shear, 1.0, c.crush};
    }
    tau_c = std::max(0.0, (1.0 - xi) * p.cohesion + p.pore_friction * compression);
    fs = std::copysign(tau_c, fs);
  }
  return {normal, fs, BondState::intact, xi, c.crush};
}

// Elastic energy a spring of crush c holds: in tension ½·F_n·(D − L) (secant, so exact on the
// softening branch too), in compression the work along its compressive curve from the crushed
// length (pore_spring_compression_energy of crushed_stretch; 0 in the gap), plus F_s²/(2·k_s,p).
inline double pore_spring_stored_energy(const PairParams& p, double stretch, double rest, double crush, double normal,
                                        double shear) {
  const double axial =
      stretch < 0.0 ? pore_spring_compression_energy(p, crushed_stretch(stretch, crush), rest) : 0.5 * normal * stretch;
  return axial + (p.ks_pore > 0.0 ? 0.5 * shear * shear / p.ks_pore : 0.0);
}

// Energy a spring of rest length L has dissipated by cracking at softening ξ: ξ·W_f with
// W_f = ½·k_n,p·u₀·u_f (exact along the tension branch; the shear branch is defined to release
// W_f over ξ ∈ [0, 1] too). A brittle spring releases what it stored at the onset, ½·k_n,p·u₀².
inline double pore_spring_fracture_work(const PairParams& p, double rest, double softening) {
  const double u0 = onset_stretch(p, rest);
  return softening * 0.5 * p.kn_pore * u0 * (softens(p, rest) ? p.softening_opening : u0);
}

// What one pore-spring applies this step: its spring (pore_spring) plus the dashpots, which act
// while the spring is intact or a crack is closed; a cracked spring transmits at most its
// friction bound μ·F_n, dashpot included.
struct PoreSpringForce {
  double normal;   // N, tension positive, dashpot included
  double shear;    // N, dashpot included
  PoreSpringResult spring;  // the spring alone and its new state (the history to keep)
};

// m: the pair's motion; mred: its reduced mass [kg] (0 without dashpots); h: Δt [s].
inline PoreSpringForce pore_spring_force(const PairParams& p, const PairMotion& m, double mred, double h, double rest,
                                         double shear, BondState state, double softening, double crush) {
  const PoreSpringResult r = pore_spring(p, m.dist, rest, shear, p.ks_pore * m.vt * h, state, softening, crush);
  double fn = r.normal, fs = r.shear;
  if (p.dashpot_ratio > 0.0 && (r.state == BondState::intact || fn != 0.0)) {
    fn += dashpot(p.dashpot_ratio, mred, p.kn_pore, m.vn);
    fs += dashpot(p.dashpot_ratio, mred, p.ks_pore, m.vt);
    if (r.state != BondState::intact) fs = coulomb_clip(fs, p.pore_friction * (-r.normal));
  }
  return {fn, fs, r};
}

}  // namespace mdem::solver::laws
