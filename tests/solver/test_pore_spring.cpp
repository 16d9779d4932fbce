// Pore-spring fracture (eq. 6–7): tension break at D > β·L at the right step, shear break when
// F_t > C + μ·F_n with the force then set to τ_c, cracked springs carry compression only.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/laws/pore_spring.hpp"
#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

double bond_force(const solver::Simulation& sim, std::size_t bond) {
  std::vector<double> f;
  sim.bond_normal_forces(f);
  return f.at(bond);
}

// Disc 0 held fixed (group "anchor"), disc 1 moved at a constant velocity (group "pull").
solver::Model pulled_pair(double vx, double vz, const solver::Material& mat, double r) {
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("pair");
  const int anchor = a.support_index("anchor");
  const int pull = a.support_index("pull");
  a.add(0.0, 0.0, r, div, anchor);
  a.add(2.0 * r, 0.0, r, div, pull);
  model.materials = {mat};
  model.loads.gravity = 0.0;
  model.loads.supports = {{}, {solver::SupportMotion::Kind::constant_velocity, vx, vz}};
  model.settings.dt = 1e-6;
  return model;
}

}  // namespace

TEST(PoreSpring, BreaksByTensionAtTheRightStep) {
  const double r = 0.005, v = 0.013;  // m/s
  solver::Material mat = fixtures::stiff_material(1e7, 1e6);
  mat.beta = 1.001;
  solver::Simulation sim(pulled_pair(v, 0.0, mat, r));
  ASSERT_EQ(sim.bonds().size(), 1u);
  const double L = sim.bonds().rest_length[0];
  // D_n = L + v·n·Δt exceeds β·L first at this step:
  const auto expected = static_cast<int64_t>(std::floor((mat.beta - 1.0) * L / (v * sim.dt()))) + 1;
  while (sim.cracks().empty() && sim.steps() < 10 * expected) ASSERT_TRUE(sim.step());
  ASSERT_EQ(sim.cracks().size(), 1u);
  EXPECT_EQ(sim.steps(), expected);
  EXPECT_EQ(sim.cracks()[0].cause, static_cast<uint8_t>(solver::BondState::cracked_tension));
  EXPECT_EQ(bond_force(sim, 0), 0.0);
}

TEST(PoreSpring, BreaksByShearAtCoulombLimitAndKeepsTauC) {
  const double r = 0.005, v = 0.01;
  solver::Material mat = fixtures::stiff_material(1e7, 1e6);
  mat.cohesion = 50.0;       // N
  mat.pore_friction = 0.0;   // τ_c = C exactly
  solver::Simulation sim(pulled_pair(0.0, v, mat, r));
  // F_t grows by k_s·v·cos θ·Δt per step; θ stays below 1e-3 rad, so cos θ = 1 to 1e-6.
  const double per_step = mat.ks_pore * v * sim.dt();
  const double n_star = mat.cohesion / per_step;
  while (sim.cracks().empty() && sim.steps() < 10 * n_star) ASSERT_TRUE(sim.step());
  ASSERT_EQ(sim.cracks().size(), 1u);
  EXPECT_EQ(sim.cracks()[0].cause, static_cast<uint8_t>(solver::BondState::cracked_shear));
  EXPECT_NEAR(static_cast<double>(sim.steps()), n_star, 1.0);
  // At the break the tangential force is set to τ_c (eq. 7).
  EXPECT_DOUBLE_EQ(std::abs(sim.bonds().shear_force[0]), mat.cohesion);
}

TEST(PoreSpring, ShearLimitGrowsWithCompression) {
  solver::PairParams p{};
  p.kn_pore = 1e7; p.ks_pore = 1e6; p.beta = 1.01; p.cohesion = 10.0; p.pore_friction = 0.5;
  // Compressed by 1e-6 m: F_n = 10 N, τ_c = 10 + 0.5·10 = 15 N.
  const auto below = solver::laws::pore_spring(p, 0.01 - 1e-6, 0.01, 14.9, 0.0, solver::BondState::intact, 0.0, 0.0);
  EXPECT_EQ(below.state, solver::BondState::intact);
  const auto above = solver::laws::pore_spring(p, 0.01 - 1e-6, 0.01, 15.1, 0.0, solver::BondState::intact, 0.0, 0.0);
  EXPECT_EQ(above.state, solver::BondState::cracked_shear);
  EXPECT_NEAR(above.shear, 15.0, 1e-9);
}

TEST(PoreSpring, CrackedCarriesCompressionNotTension) {
  solver::PairParams p{};
  p.kn_pore = 1e7; p.ks_pore = 1e6; p.beta = 1.01; p.cohesion = 10.0; p.pore_friction = 0.5;
  const double L = 0.01;
  for (auto state : {solver::BondState::cracked_tension, solver::BondState::cracked_shear}) {
    const auto pulled = solver::laws::pore_spring(p, L + 1e-6, L, 5.0, 1.0, state, state == solver::BondState::intact ? 0.0 : 1.0, 0.0);
    EXPECT_EQ(pulled.normal, 0.0);
    EXPECT_EQ(pulled.shear, 0.0);
    const auto pushed = solver::laws::pore_spring(p, L - 1e-6, L, 5.0, 1.0, state, state == solver::BondState::intact ? 0.0 : 1.0, 0.0);
    EXPECT_NEAR(pushed.normal, -10.0, 1e-9);      // k·δ = 1e7 · 1e-6, compression
    EXPECT_NEAR(pushed.shear, 0.5 * 10.0, 1e-9);  // friction limit μ·F_n, not 5 + 1
    const auto small = solver::laws::pore_spring(p, L - 1e-6, L, 3.0, 1.0, state, state == solver::BondState::intact ? 0.0 : 1.0, 0.0);
    EXPECT_NEAR(small.shear, 4.0, 1e-12);         // below the limit it stays elastic
    EXPECT_EQ(pushed.state, state);               // a crack never heals
  }
}

// Two free discs fly apart on one pore-spring that cracks by tension at a quarter of the
// stretch it would reach: from then on no force may act, so their relative velocity stays what
// energy conservation says, v² = v0² − k·s*²/m_red (s* = (β − 1)·L, the stretch at the break),
// and they separate in a straight line. Watches the motion the integrator produces.
TEST(PoreSpring, CrackedSpringLetsTwoDiscsSeparateFreely) {
  const double r = 0.005, kn = 1e7, spacing = 2.2 * r, v0 = 0.02;  // relative speed [m/s]
  solver::Material mat = fixtures::stiff_material(kn, 0.0);
  mat.alpha = 1.2;
  mat.kn_contact = 0.0;  // the gap keeps the element springs apart anyway
  const double m = mat.density * std::acos(-1.0) * r * r * 0.1, mred = 0.5 * m;
  const double w = std::sqrt(kn / mred), amplitude = v0 / w;
  const double s_star = 0.5 * amplitude;  // the break at half the amplitude: v = v0·sqrt(3/4)
  mat.beta = 1.0 + s_star / spacing;
  solver::Model model = fixtures::two_discs(r, spacing, mat, mat, true);
  model.settings.dt = 1e-3 / w;  // the stretch passes s* by at most v·Δt = 1.7e-3 s*
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = -0.5 * v0;
  d.kin[1].vx = 0.5 * v0;
  while (sim.cracks().empty() && sim.steps() < 100000) ASSERT_TRUE(sim.step());
  ASSERT_EQ(sim.cracks().size(), 1u);
  EXPECT_EQ(sim.cracks()[0].cause, static_cast<uint8_t>(solver::BondState::cracked_tension));
  ASSERT_TRUE(sim.step());  // the step after the break: no force has acted since it
  const double v_break = d.kin[1].vx - d.kin[0].vx, x_break = d.kin[1].x - d.kin[0].x, t_break = sim.time();
  // The spring did work until the stretch passed s* (by at most 1.7e-3 s*): v² is low by at most
  // k·(2·1.7e-3)·s*²/m_red = 3.4e-3·(v0²/4), i.e. v by 6e-4 of itself.
  EXPECT_NEAR(v_break / (v0 * std::sqrt(0.75)), 1.0, 1e-3);
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(sim.step());
  // Free flight: the relative velocity is constant and the gap grows linearly (round-off only).
  EXPECT_NEAR(d.kin[1].vx - d.kin[0].vx, v_break, 1e-12 * v0);
  EXPECT_NEAR(d.kin[1].x - d.kin[0].x, x_break + v_break * (sim.time() - t_break), 1e-9 * spacing);
  EXPECT_EQ(d.kin[0].vz, 0.0);
  EXPECT_EQ(bond_force(sim, 0), 0.0);  // and the run file's bond force says so
}

// More bonds breaking in one step than the pair loop's lock-free buffer holds (64 + M/128):
// 300 identical pulled pairs, far apart, crack in the same step. Every crack is logged once,
// in bond order, with its discs, whatever the thread count.
TEST(PoreSpring, ManyBreaksInOneStepAreAllLoggedOnceInBondOrder) {
  const double r = 0.005, v = 0.013;
  solver::Material mat = fixtures::stiff_material(1e7, 1e6);
  mat.beta = 1.001;
  std::vector<std::vector<solver::CrackEvent>> logs;
  for (int threads : {1, 2}) {
    solver::Model model = pulled_pair(v, 0.0, mat, r);
    auto& a = model.assembly;
    const int pairs = 300;
    for (int k = 1; k < pairs; ++k) {  // copies of the pair, 1 m apart: dx, dz bit-identical to the first's
      a.add(0.0, static_cast<double>(k), r, a.division[0], a.support[0]);
      a.add(2.0 * r, static_cast<double>(k), r, a.division[1], a.support[1]);
    }
    model.settings.threads = threads;
    solver::Simulation sim(std::move(model));
    ASSERT_EQ(sim.bonds().size(), static_cast<std::size_t>(pairs));
    while (sim.cracks().empty() && sim.steps() < 100000) ASSERT_TRUE(sim.step());
    const auto& cracks = sim.cracks();
    ASSERT_EQ(cracks.size(), static_cast<std::size_t>(pairs)) << "all in one step";
    const auto ends = sim.bond_ends();
    for (std::size_t q = 0; q < cracks.size(); ++q) {
      EXPECT_EQ(cracks[q].bond, static_cast<int32_t>(q));
      EXPECT_EQ(cracks[q].i, ends[q][0]);
      EXPECT_EQ(cracks[q].j, ends[q][1]);
      EXPECT_EQ(cracks[q].time, cracks[0].time);
    }
    logs.push_back(cracks);
  }
  for (std::size_t q = 0; q < logs[0].size(); ++q) {
    EXPECT_EQ(logs[0][q].x, logs[1][q].x);
    EXPECT_EQ(logs[0][q].z, logs[1][q].z);
  }
}

// A cracked spring closed in compression and sliding fast: its dashpot may not push the
// tangential force past the friction bound μ·F_n (the force the integrator applies, as the
// force pass calls it). Intact, the same dashpot adds freely.
TEST(PoreSpring, CrackedSpringTransmitsAtMostItsFrictionDashpotIncluded) {
  solver::PairParams p{};
  p.kn_pore = 1e7; p.ks_pore = 1e6; p.beta = 1.01; p.cohesion = 1e9; p.pore_friction = 0.5; p.dashpot_ratio = 0.5;
  const double L = 0.01, mred = 0.01, h = 1e-6;
  const solver::laws::PairMotion sliding{L - 1e-6, 1.0, 0.0, 0.0, 1.0};  // compressed by 1 µm, v_t = 1 m/s
  const auto cracked = solver::laws::pore_spring_force(p, sliding, mred, h, L, 0.0, solver::BondState::cracked_shear, 1.0, 0.0);
  EXPECT_NEAR(cracked.normal, -10.0, 1e-9);           // k·δ; no normal dashpot at v_n = 0
  EXPECT_NEAR(cracked.shear, 0.5 * 10.0, 1e-9);       // μ·F_n, though k_s·v_t·h + dashpot ≈ 101 N
  const auto intact = solver::laws::pore_spring_force(p, sliding, mred, h, L, 0.0, solver::BondState::intact, 0.0, 0.0);
  EXPECT_NEAR(intact.shear, 1e6 * 1.0 * h + 2.0 * 0.5 * std::sqrt(mred * 1e6) * 1.0, 1e-9);
}
