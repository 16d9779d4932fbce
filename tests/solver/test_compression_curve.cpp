// The pore-springs' compressive curve (solver/laws/pore_spring.hpp, docs/method.md "Compressive
// curve"), watched in the motion the integrator produces: a pair pushed together at a constant
// speed follows Sargin's curve (EC2 eq. 3.14 written for one spring) to its peak and the
// plateau after it; two discs thrown at each other turn where the work of that curve has taken
// their kinetic energy, the plateau's part of it is crushing work, and they fly apart with what
// the curve stores up to its peak. The expected values
// are written here from EC2's formula, σ/f = (k·η − η²)/(1 + (k − 2)·η), not by calling the law.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/laws/pore_spring.hpp"
#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

// EC2 eq. 3.14 with f = 1: the spring's force over its peak force at η = e/ε_p ≤ 1, 1 beyond.
double ec2_shape(double k, double eta) { return eta >= 1.0 ? 1.0 : (k * eta - eta * eta) / (1.0 + (k - 2.0) * eta); }

// The work of that curve from 0 to stretch s (compression: s > 0 here), by the midpoint rule.
double ec2_work(double kn, double L, double ep, double k, double s) {
  const int n = 200000;
  double w = 0.0;
  for (int i = 0; i < n; ++i) {
    const double si = (i + 0.5) * s / n;
    w += kn * L * ep / k * ec2_shape(k, si / (L * ep)) * s / n;
  }
  return w;
}

solver::Material curved_material(double kn, double ep, double k) {
  solver::Material m = fixtures::stiff_material(kn, 0.0);
  m.kn_contact = 0.0;  // the pore-spring alone
  m.ks_contact = 0.0;
  m.compression_peak_strain = ep;
  m.compression_shape = k;
  return m;
}

double bond_force(const solver::Simulation& sim) {
  std::vector<double> f;
  sim.bond_normal_forces(f);
  return f.at(0);
}

}  // namespace

// Pushed at 1e-3 m/s (1e-9 m a step: 1e-4 of the peak stretch), the spring's force is the curve's
// at every step, to the peak k_n,p·L·ε_p/k at e = ε_p and flat after it; a linear spring (the
// paper's) would be 2.5× the peak force at e = ε_p, a curve of another shape k misses by > 3%.
TEST(CompressionCurve, PushedPairFollowsSarginsCurveToThePlateau) {
  const double r = 0.005, kn = 1e7, ep = 1e-3, k = 2.5, v = 1e-3;
  solver::Material mat = curved_material(kn, ep, k);
  mat.alpha = 1.2;
  solver::Model model = fixtures::two_discs(r, 2.2 * r, mat, mat, true);
  auto& a = model.assembly;
  a.support[0] = a.support_index("anchor");
  a.support[1] = a.support_index("push");
  model.loads.supports = {{}, {solver::SupportMotion::Kind::constant_velocity, -v, 0.0}};
  model.settings.dt = 1e-6;
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  const double L = sim.bonds().rest_length[0];
  ASSERT_NEAR(L, 2.2 * r, 1e-12);
  const double peak = kn * L * ep / k;
  double worst = 0.0, at_peak = 0.0;
  while (sim.steps() < 16500) {  // to e = 1.5·ε_p
    ASSERT_TRUE(sim.step());
    const double s = L - (sim.discs().kin[1].x - sim.discs().kin[0].x);  // compression > 0
    const double f = -bond_force(sim);
    worst = std::max(worst, std::abs(f - peak * ec2_shape(k, s / (L * ep))) / peak);
    if (std::abs(s / (L * ep) - 1.0) < 1e-4) at_peak = f;
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(at_peak / peak, 1.0, 1e-6);
  EXPECT_EQ(sim.cracks().size(), 0u);
  // On the plateau the spring holds the work to the peak and has dissipated the rest as crushing.
  const double s_end = L - (sim.discs().kin[1].x - sim.discs().kin[0].x);
  const solver::Observables o = sim.observe();
  EXPECT_NEAR(o.strain_energy / ec2_work(kn, L, ep, k, L * ep), 1.0, 1e-6);
  EXPECT_NEAR(o.crushing_work / (peak * (s_end - L * ep)), 1.0, 1e-9);
}

// Two free discs thrown at each other at v0 on one curved spring (no dashpot, no damping), with
// 1.3× the curve's work to its peak: they turn where the curve's work, plateau included, equals
// ½·m_red·v0². The plateau is plastic (crushing, physics version 6): at the turn the spring holds
// only the work to the peak, w_p, the rest, e0 − w_p, is crushing work, and kinetic + strain +
// crushing energy stays e0 at every step. Unloading retraces the curve shifted by the crush
// c = s_max − L·ε_p (so a crushed spring unloads at its initial tangent), the force is 0 once the
// discs are closer than the crushed length, and they fly apart at v0·√(w_p/e0), not v0 (which an
// elastic plateau, physics version 5, gives back).
TEST(CompressionCurve, ThrownDiscsCrushTheSpringAndFlyApartWithTheCurvesElasticEnergyOnly) {
  const double r = 0.005, kn = 1e7, ep = 1e-3, k = 2.0;
  for (const double shape : {1.5, k, 3.0}) {  // the closed form's three cases: k − 2 < 0, = 0, > 0
    solver::Material mat = curved_material(kn, ep, shape);
    mat.alpha = 1.2;
    solver::Model model = fixtures::two_discs(r, 2.2 * r, mat, mat, true);
    const double m = mat.density * std::acos(-1.0) * r * r * 0.1, mred = 0.5 * m;
    const double L = 2.2 * r, peak = kn * L * ep / shape;
    const double w_peak = ec2_work(kn, L, ep, shape, L * ep);
    const double v0 = std::sqrt(2.0 * 1.3 * w_peak / mred);  // 1.3× the work to the peak: into the plateau
    model.settings.dt = 2e-3 / std::sqrt(kn / mred);
    solver::Simulation sim(std::move(model));
    auto& d = const_cast<solver::Discs&>(sim.discs());
    d.kin[0].vx = 0.5 * v0;
    d.kin[1].vx = -0.5 * v0;
    const double e0 = 0.5 * mred * v0 * v0;
    double smax = 0.0, strain_at_turn = 0.0, crushing_at_turn = 0.0, worst_balance = 0.0, worst_unload = 0.0;
    bool turned = false, unloading = false;
    int gap_steps = 0;
    while (sim.steps() < 200000) {
      ASSERT_TRUE(sim.step());
      const double s = L - (d.kin[1].x - d.kin[0].x);
      const solver::Observables o = sim.observe();
      worst_balance = std::max(worst_balance, std::abs(o.kinetic_energy + o.strain_energy + o.crushing_work - e0) / e0);
      if (s > smax) {
        smax = s;
        strain_at_turn = o.strain_energy;
        crushing_at_turn = o.crushing_work;
      } else {
        unloading = true;
      }
      if (unloading && s > 0.0) {  // on the way back: the curve from the crushed length, or nothing
        const double c = smax - L * ep, f = -bond_force(sim);
        const double expected = s > c ? peak * ec2_shape(shape, (s - c) / (L * ep)) : 0.0;
        worst_unload = std::max(worst_unload, std::abs(f - expected) / peak);
        gap_steps += s < c;
      }
      if (d.kin[1].vx - d.kin[0].vx > 0.0 && s < 0.0) { turned = true; break; }
    }
    ASSERT_TRUE(turned) << "k " << shape;
    EXPECT_NEAR(ec2_work(kn, L, ep, shape, smax) / e0, 1.0, 2e-3) << "k " << shape;  // one step moves s by ~1e-3·smax
    EXPECT_NEAR(strain_at_turn / w_peak, 1.0, 2e-3) << "k " << shape;
    EXPECT_NEAR(crushing_at_turn / (e0 - w_peak), 1.0, 1e-2) << "k " << shape;  // 0.3·e0: the 2e-3 above, ×3.3
    EXPECT_NEAR(sim.observe().crushing_work, peak * (smax - L * ep), 1e-12 * e0) << "k " << shape;
    EXPECT_LT(worst_balance, 2e-3) << "k " << shape;
    EXPECT_LT(worst_unload, 1e-9) << "k " << shape;
    EXPECT_GT(gap_steps, 10) << "k " << shape;  // the discs crossed the crushed length's gap
    EXPECT_NEAR((d.kin[1].vx - d.kin[0].vx) / v0, std::sqrt(w_peak / e0), 1e-3) << "k " << shape;
  }
}

// The law's own closed-form work against the midpoint rule, on both sides of the peak.
TEST(CompressionCurve, StoredEnergyIsTheIntegralOfTheForce) {
  solver::PairParams p{};
  p.kn_pore = 1e7;
  p.compression_peak_strain = 2e-3;
  const double L = 0.01;
  // k − 2 small: the series of the closed form (|k − 2| < 1e-3) and the closed form just past it.
  for (const double k : {1.2, 1.9995, 2.0, 2.0 + 1e-7, 2.0005, 2.0011, 2.6, 5.0}) {
    p.compression_shape = k;
    for (const double eta : {0.1, 0.7, 1.0, 1.8}) {
      const double s = eta * L * p.compression_peak_strain;
      EXPECT_NEAR(solver::laws::pore_spring_compression_energy(p, -s, L) / ec2_work(p.kn_pore, L, 2e-3, k, s), 1.0, 1e-6)
          << "k " << k << " eta " << eta;
    }
  }
  p.compression_peak_strain = 0.0;  // linear: ½·k·s²
  EXPECT_DOUBLE_EQ(solver::laws::pore_spring_compression_energy(p, -1e-5, L), 0.5 * 1e7 * 1e-10);
  EXPECT_DOUBLE_EQ(solver::laws::pore_spring_compression(p, -1e-5, L, 0.0).normal, -1e7 * 1e-5);
}
