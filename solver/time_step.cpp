// The time step of eq. 11 and the spring–mass limit (docs/method.md, "Integration and time
// step"): one function, called once at set-up; `mdem run` prints which limit governs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "solver/laws/steel_bar.hpp"
#include "solver/simulation.hpp"

namespace mdem::solver {

TimeStepChoice choose_time_step(const Discs& d, const Bonds& b, const Contacts& c, const PairTable& t,
                                const Settings& s) {
  const std::size_t n = d.size();
  std::vector<double> k_sum(n, 0.0);
  // Rotation: Gershgorin's bound on the mass-normalised row of φ_i, Σ k_t·(ℓ_i²/I_i + ℓ_i ℓ_j/√(I_i I_j)
  // + ℓ_i/√(I_i m_i) + ℓ_i/√(I_i m_j)), ℓ = r + g/2 (laws/relative_motion.hpp): a pore-spring across
  // a gap turns its discs with a longer arm than their radius, and a small disc bonded far out
  // turns faster than it translates.
  std::vector<double> rot_bound(n, 0.0);
  double arm_ratio = 1.0;  // largest ℓ/r: a dashpot of ratio ζ on the translation is ζ·ℓ/r on the turn
  auto add_rotation = [&](std::size_t i, std::size_t j, double dist, double kt) {
    const double half_gap = 0.5 * (dist - d.kin[i].radius - d.kin[j].radius);
    const double li = d.kin[i].radius + half_gap, lj = d.kin[j].radius + half_gap;
    const double Ii = 0.5 * d.mass[i] * d.kin[i].radius * d.kin[i].radius;
    const double Ij = 0.5 * d.mass[j] * d.kin[j].radius * d.kin[j].radius;
    arm_ratio = std::max({arm_ratio, li / d.kin[i].radius, lj / d.kin[j].radius});
    rot_bound[i] += kt * (li * li / Ii + li * lj / std::sqrt(Ii * Ij) + li / std::sqrt(Ii * d.mass[i]) + li / std::sqrt(Ii * d.mass[j]));
    rot_bound[j] += kt * (lj * lj / Ij + li * lj / std::sqrt(Ii * Ij) + lj / std::sqrt(Ij * d.mass[j]) + lj / std::sqrt(Ij * d.mass[i]));
  };
  double dmin = std::numeric_limits<double>::max();
  double vmax = 0.0;
  c.for_each_bond([&](int32_t pair, int32_t i, int32_t j, int32_t q) {
    const PairParams& p = t.rows[c.row(static_cast<std::size_t>(pair))];
    const double rest = b.rest_length[static_cast<std::size_t>(q)];
    const double k = p.kn_pore + p.ks_pore + p.kn_contact + p.ks_contact + laws::bar_stiffness(p, rest) +
                     laws::bar_dowel_stiffness(p, rest);
    k_sum[static_cast<std::size_t>(i)] += k;
    k_sum[static_cast<std::size_t>(j)] += k;
    add_rotation(static_cast<std::size_t>(i), static_cast<std::size_t>(j), rest,
                 p.ks_pore + p.ks_contact + laws::bar_dowel_stiffness(p, rest));
    dmin = std::min(dmin, b.rest_length[static_cast<std::size_t>(q)]);
    // P-wave speed of a triangular lattice of these springs (docs/calibration.md):
    // E·t = 2√3·kn(kn+ks)/(3kn+ks), ρ_disc·t = m/(π r²), V = sqrt(E t / (ρ t)).
    const double kn = p.kn_pore + p.kn_contact + laws::bar_stiffness(p, rest);
    const double ks = p.ks_pore + p.ks_contact + laws::bar_dowel_stiffness(p, rest);
    if (kn > 0.0) {
      const double et = 2.0 * std::sqrt(3.0) * kn * (kn + ks) / (3.0 * kn + ks);
      const double mi = d.mass[i], ri = d.kin[i].radius;
      const double rho_t = mi / (std::numbers::pi * ri * ri);
      vmax = std::max(vmax, std::sqrt(et / rho_t));
    }
  });
  // Each bond above already counts its element spring (in parallel under compression). Other
  // pairs count where they act now (overlap) or will act at once: unbonded neighbours that
  // (nearly) touch.
  c.for_each([&](int32_t q, int32_t pi, int32_t pj) {
    const auto i = static_cast<std::size_t>(pi), j = static_cast<std::size_t>(pj);
    const double dx = d.kin[j].x - d.kin[i].x, dz = d.kin[j].z - d.kin[i].z;
    const double dist = std::sqrt(dx * dx + dz * dz);
    const double reach = d.kin[i].radius + d.kin[j].radius;
    const PairParams& p = t.rows[c.row(static_cast<std::size_t>(q))];
    const bool bonded = p.bonded && dist < p.alpha * reach;
    const bool overlap = dist < reach * (1.0 - 1e-9);  // round-off of a touching lattice is not overlap
    if (!overlap && (bonded || dist > 1.02 * reach)) return;
    k_sum[i] += p.kn_contact + p.ks_contact;
    k_sum[j] += p.kn_contact + p.ks_contact;
    add_rotation(i, j, dist, p.ks_contact);
    dmin = std::min(dmin, dist);
  });
  double spring_mass = std::numeric_limits<double>::max(), turning = std::numeric_limits<double>::max();
  for (std::size_t k = 0; k < n; ++k)
    if (d.support[k] == 0) {
      if (k_sum[k] > 0.0) spring_mass = std::min(spring_mass, std::sqrt(d.mass[k] / k_sum[k]));
      // The translation's sqrt(m/Σk) stands for a Gershgorin bound of 2Σk/m; the same margin here.
      if (rot_bound[k] > 0.0) turning = std::min(turning, std::sqrt(2.0 / rot_bound[k]));
    }
  // Dashpots shrink the stable step of the explicit scheme: ω·Δt < 2(√(1+ζ²) − ζ). With
  // ω ≤ sqrt(2Σk/m) (Gershgorin) and ζ of a mode up to twice a spring's (relative-velocity
  // dashpots on both sides), Δt ≤ √2·(√(1+4ζ²) − 2ζ)·sqrt(m/Σk); it binds above ζ ≈ 0.55.
  double zeta = 0.0;
  for (const PairParams& p : t.rows) zeta = std::max(zeta, p.dashpot_ratio);
  const double damped = std::sqrt(2.0) * (std::sqrt(1.0 + 4.0 * zeta * zeta) - 2.0 * zeta);
  const double zeta_turn = zeta * arm_ratio;
  const double damped_turn = std::sqrt(2.0) * (std::sqrt(1.0 + 4.0 * zeta_turn * zeta_turn) - 2.0 * zeta_turn);
  TimeStepChoice choice;
  const double moving = std::min(s.dt_safety, damped) * spring_mass, turn = std::min(s.dt_safety, damped_turn) * turning;
  choice.spring_mass = std::min(moving, turn);
  choice.eq11 = vmax > 0.0 ? 0.5 * dmin / vmax : std::numeric_limits<double>::max();
  if (s.dt > 0.0) {
    choice.dt = s.dt;
    choice.criterion = "given in the input";
  } else if (choice.spring_mass <= choice.eq11) {
    choice.dt = choice.spring_mass;
    if (turn < moving)
      choice.criterion = "turning limit " + std::to_string(std::min(s.dt_safety, damped_turn)) +
                         " x min sqrt(2/Gershgorin bound of a disc's rotation)" +
                         (damped_turn < s.dt_safety ? " with dashpots (zeta " + std::to_string(zeta_turn) + " on the turn)" : "");
    else
    choice.criterion = damped < s.dt_safety
                           ? "spring-mass limit with dashpots (zeta " + std::to_string(zeta) + ") " +
                                 std::to_string(damped) + " x min sqrt(m/sum k)"
                           : "spring-mass limit " + std::to_string(s.dt_safety) + " x min sqrt(m/sum k)";
  } else {
    choice.dt = choice.eq11;
    choice.criterion = "eq. 11: 0.5 x D_min / V_p";
  }
  if (!(choice.dt < 1e300)) {  // nothing connected: free fall, no spring limits the step
    choice.dt = s.dt > 0.0 ? s.dt : 1e-4;
    choice.criterion = s.dt > 0.0 ? "given in the input" : "no springs: default 1e-4 s";
  }
  if (s.dt_factor != 1.0) {
    choice.dt *= s.dt_factor;
    choice.criterion += " x factor " + std::to_string(s.dt_factor);
  }
  return choice;
}

}  // namespace mdem::solver
