// The softening branch of the pore-spring law (solver/laws/pore_spring.hpp, docs/method.md
// "Softening pore-springs"), watched in the motion the integrator produces: the energy a crack
// takes out of two flying discs, the force–stretch line of a spring pulled apart, its secant
// unloading, the shear branch, and the fracture work the run file reports. The expected values
// are written from the law's definition (onset k·u₀ at u₀ = (β − 1)·L, zero at u_f, W_f =
// ½·k·u₀·u_f), not by calling the law.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/laws/pore_spring.hpp"
#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

double bond_force(const solver::Simulation& sim) {
  std::vector<double> f;
  sim.bond_normal_forces(f);
  return f.at(0);
}

// Disc 0 held (group "anchor"), disc 1 moved by the prescribed velocity (group "pull").
solver::Model pulled_pair(double r, const solver::Material& mat, double vx, double vz) {
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("pair");
  a.add(0.0, 0.0, r, div, a.support_index("anchor"));
  a.add(2.0 * r, 0.0, r, div, a.support_index("pull"));
  model.materials = {mat};
  model.loads.gravity = 0.0;
  model.loads.supports = {{}, {solver::SupportMotion::Kind::constant_velocity, vx, vz}};
  model.settings.dt = 1e-6;
  return model;
}

solver::Material softening_material(double kn, double ks, double strain_limit, double uf) {
  solver::Material m = fixtures::stiff_material(kn, ks);
  m.kn_contact = 0.0;
  m.ks_contact = 0.0;
  m.beta = 1.0 + strain_limit;
  m.softening_opening = uf;
  return m;
}

}  // namespace

// Two free discs fly apart on one softening spring. The crack takes W_f = ½·k·u₀·u_f out of
// their motion and nothing else does (no dashpot, no damping), so after the full separation
// ½·m_red·v² = ½·m_red·v0² − W_f. A branch that dissipated twice G_f (u_f doubled) or none
// (the one-step break) misses by 5–10% here.
TEST(Softening, CrackTakesExactlyItsFractureWorkOutOfTheMotion) {
  const double r = 0.005, kn = 1e7, spacing = 2.2 * r, v0 = 0.3;
  const double u0 = 1e-6, uf = 20e-6;
  solver::Material mat = softening_material(kn, 0.0, u0 / spacing, uf);
  mat.alpha = 1.2;
  const double m = mat.density * std::acos(-1.0) * r * r * 0.1, mred = 0.5 * m;
  const double wf = 0.5 * kn * u0 * uf;
  ASSERT_GT(0.5 * mred * v0 * v0, 2.0 * wf);  // enough to break it
  solver::Model model = fixtures::two_discs(r, spacing, mat, mat, true);
  model.settings.dt = 1e-3 / std::sqrt(kn / mred);
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = -0.5 * v0;
  d.kin[1].vx = 0.5 * v0;
  while (sim.cracks().empty() && sim.steps() < 1000000) ASSERT_TRUE(sim.step());
  ASSERT_EQ(sim.cracks().size(), 1u);
  EXPECT_EQ(sim.cracks()[0].cause, static_cast<uint8_t>(solver::BondState::cracked_tension));
  ASSERT_TRUE(sim.step());
  const double v = d.kin[1].vx - d.kin[0].vx;
  const double expected = std::sqrt(v0 * v0 - 2.0 * wf / mred);
  // The stretch moves by v·Δt ≈ 9e-3·u₀ per step and the force is continuous (velocity
  // Verlet: second order in that), far below 1e-4 of the work.
  EXPECT_NEAR(v / expected, 1.0, 1e-4);
  EXPECT_NEAR(sim.observe().fracture_work / wf, 1.0, 1e-12);  // ξ = 1: all of W_f, as reported
  EXPECT_EQ(bond_force(sim), 0.0);
}

// Pulled at a constant speed, the spring's force follows k·u up to k·u₀ at u₀ = (β − 1)·L, then
// the straight line down to 0 at u_f, where it cracks (state 2); the fracture work the run file
// reports follows ½·u₀·(k·u − F) (the area under the line less what unloading would give back).
TEST(Softening, PulledSpringFollowsTheLineToFullSeparation) {
  const double r = 0.005, kn = 1e7, L = 2.0 * r, u0 = 2e-6, uf = 10e-6, v = 1e-3;  // v·Δt = 1e-9 m
  const solver::Material mat = softening_material(kn, 1e6, u0 / L, uf);
  solver::Simulation sim(pulled_pair(r, mat, v, 0.0));
  ASSERT_EQ(sim.bonds().size(), 1u);
  ASSERT_DOUBLE_EQ(sim.bonds().rest_length[0], L);
  double peak = 0.0, peak_stretch = 0.0, worst_line = 0.0, worst_work = 0.0;
  while (sim.cracks().empty() && sim.steps() < 200000) {
    ASSERT_TRUE(sim.step());
    const double u = sim.discs().kin[1].x - sim.discs().kin[0].x - L;
    const double f = bond_force(sim);
    if (f > peak) { peak = f; peak_stretch = u; }
    if (u > u0 && sim.cracks().empty()) {
      const double line = kn * u0 * (uf - u) / (uf - u0);
      worst_line = std::max(worst_line, std::abs(f - line) / (kn * u0));
      worst_work = std::max(worst_work, std::abs(sim.observe().fracture_work - 0.5 * u0 * (kn * u - f)) / (kn * u0 * uf));
    }
  }
  ASSERT_EQ(sim.cracks().size(), 1u);
  EXPECT_NEAR(peak / (kn * u0), 1.0, 1e-3);          // one step of stretch is 5e-4 of u₀
  EXPECT_NEAR(peak_stretch / u0, 1.0, 1e-3);
  EXPECT_LT(worst_line, 1e-9);
  EXPECT_LT(worst_work, 1e-9);
  const double u_break = sim.discs().kin[1].x - sim.discs().kin[0].x - L;
  EXPECT_NEAR(u_break / uf, 1.0, 1e-3);
  EXPECT_EQ(sim.cracks()[0].cause, static_cast<uint8_t>(solver::BondState::cracked_tension));
}

// Unloading goes to the origin (secant), reloading comes back along it to the envelope, and a
// closed crack takes compression at the full stiffness: a damaged spring does not lose its
// compressive stiffness.
TEST(Softening, UnloadsAlongTheSecantAndTakesCompressionAtFullStiffness) {
  solver::PairParams p{};
  p.kn_pore = 1e7; p.ks_pore = 1e6; p.beta = 1.0001; p.cohesion = 1e9; p.pore_friction = 0.5;
  const double L = 0.01, u0 = 1e-6;
  p.softening_opening = 11e-6;  // ξ = (u − u₀)/(u_f − u₀): u = 6e-6 gives ξ = 0.5
  const auto at = [&](double u, double xi) {
    return solver::laws::pore_spring(p, L + u, L, 0.0, 0.0, solver::BondState::intact, xi, 0.0);
  };
  const auto half = at(6e-6, 0.0);
  EXPECT_NEAR(half.softening, 0.5, 1e-9);
  EXPECT_NEAR(half.normal, 0.5 * p.kn_pore * u0, 1e-9 * p.kn_pore * u0);
  const auto back = at(3e-6, half.softening);  // half way back to the origin: half the force
  EXPECT_NEAR(back.normal, 0.25 * p.kn_pore * u0, 1e-9 * p.kn_pore * u0);
  EXPECT_EQ(back.softening, half.softening);   // unloading does not soften
  const auto pushed = at(-1e-6, half.softening);
  EXPECT_NEAR(pushed.normal, -p.kn_pore * 1e-6, 1e-9 * p.kn_pore * 1e-6);
  EXPECT_EQ(pushed.state, solver::BondState::intact);
  // The cohesion left is (1 − ξ)·C: a shear force of 0.6·C at ξ = 0.5 and no normal force slips.
  p.cohesion = 10.0;
  const auto sheared = solver::laws::pore_spring(p, L, L, 6.0, 0.0, solver::BondState::intact, 0.5, 0.0);
  EXPECT_GT(sheared.softening, 0.5);
  EXPECT_LT(std::abs(sheared.shear), 5.0 + 1e-12);
}

// Sheared with no normal force and no friction, the spring carries k_s·s up to C, then its
// cohesion falls with the slip beyond it and reaches 0 when the cohesion alone has done W_f of
// work, at a total slip s_f = 2·W_f/C; the tangential spring's elastic energy comes back as it
// unloads, so the work of the tangential force over the whole history is W_f.
TEST(Softening, ShearBranchDissipatesItsFractureWork) {
  const double r = 0.005, kn = 1e7, ks = 2e6, L = 2.0 * r, u0 = 2e-6, uf = 10e-6, v = 1e-3;
  solver::Material mat = softening_material(kn, ks, u0 / L, uf);
  mat.cohesion = 4.0;  // N: reached at a slip of 2e-6 m
  mat.pore_friction = 0.0;
  solver::Simulation sim(pulled_pair(r, mat, 0.0, v));
  const double wf = 0.5 * kn * u0 * uf;
  double work = 0.0, last_s = 0.0, last_f = 0.0, peak = 0.0;
  while (sim.cracks().empty() && sim.steps() < 400000) {
    ASSERT_TRUE(sim.step());
    const double s = sim.discs().kin[1].z - sim.discs().kin[0].z;
    const double f = std::abs(sim.bonds().shear_force[0]);
    work += 0.5 * (f + last_f) * (s - last_s);
    last_s = s; last_f = f; peak = std::max(peak, f);
  }
  ASSERT_EQ(sim.cracks().size(), 1u);
  EXPECT_EQ(sim.cracks()[0].cause, static_cast<uint8_t>(solver::BondState::cracked_shear));
  EXPECT_NEAR(peak / mat.cohesion, 1.0, 1e-3);
  // The trapezoid over 1e-9 m steps, and rotation of the pair by at most s/L = 5e-3 rad, keep
  // the sum within 1e-3 of the exact value.
  EXPECT_NEAR(work / wf, 1.0, 1e-3);
  EXPECT_NEAR(last_s / (2.0 * wf / mat.cohesion), 1.0, 1e-3);
}

// A spring too long for its fracture energy (u_f ≤ u₀) breaks in one step as the paper's law:
// the same step and the same state as with no softening at all.
TEST(Softening, SpringTooLongForItsFractureEnergyBreaksInOneStep) {
  solver::PairParams p{};
  p.kn_pore = 1e7; p.ks_pore = 1e6; p.beta = 1.001; p.cohesion = 1e9; p.pore_friction = 0.5;
  const double L = 0.01;
  p.softening_opening = 0.9 * (p.beta - 1.0) * L;
  EXPECT_FALSE(solver::laws::softens(p, L));
  const auto r = solver::laws::pore_spring(p, L * (p.beta + 1e-9), L, 0.0, 0.0, solver::BondState::intact, 0.0, 0.0);
  EXPECT_EQ(r.state, solver::BondState::cracked_tension);
  EXPECT_EQ(r.normal, 0.0);
  EXPECT_TRUE(solver::laws::softens(p, 0.5 * L));  // half as long: it softens
}
