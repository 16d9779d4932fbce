// Δt obeys eq. 11 and the spring–mass limit; 5× that step is caught as unstable.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

TEST(TimeStep, SatisfiesEq11AndSpringMassLimit) {
  const double r = 0.005, kn = 2e7, ks = 5e6;
  solver::Model model = fixtures::lattice(20, 10, r, 2.0 * r, fixtures::stiff_material(kn, ks));
  solver::Simulation sim(std::move(model));
  const auto& d = sim.discs();
  const double m = d.mass[0];
  // Worked by hand: an interior disc has 6 bonds of kn + ks, each counted with its element
  // spring (kn + ks) in parallel, as under compression: Σk = 12 (kn + ks).
  const double k_sum = 6.0 * 2.0 * (kn + ks);
  EXPECT_LE(sim.dt(), 0.5 * std::sqrt(m / k_sum) * (1 + 1e-12));
  // Eq. 11 with V_p of the lattice (pore + element springs in parallel).
  const double kn_t = 2 * kn, ks_t = 2 * ks;
  const double et = 2.0 * std::sqrt(3.0) * kn_t * (kn_t + ks_t) / (3.0 * kn_t + ks_t);
  const double vp = std::sqrt(et / (m / (M_PI * r * r)));
  EXPECT_LT(sim.dt(), 2.0 * r / vp);
  EXPECT_FALSE(sim.time_step().criterion.empty());
}

TEST(TimeStep, FiveTimesTheStepIsDetectedAsUnstable) {
  const double r = 0.005;
  auto standing = [&](double factor) {
    solver::Model m = fixtures::lattice(20, 10, r, 2.0 * r, fixtures::stiff_material(2e7, 5e6));
    const int ground = m.assembly.support_index("ground");
    for (int i = 0; i < 20; ++i) m.assembly.support[i] = ground;  // bottom row held
    m.loads.gravity = 9.81;  // loads the block against its support: every mode is excited
    m.settings.dt_factor = factor;
    return m;
  };
  solver::Simulation sim(standing(5.0));
  bool stable = true;
  for (int k = 0; k < 20000 && stable; ++k) stable = sim.step();
  EXPECT_FALSE(stable) << "dt " << sim.dt() << " " << sim.time_step().criterion << " steps " << sim.steps();
  EXPECT_NE(sim.instability().find("unstable at step"), std::string::npos);
  EXPECT_NE(sim.instability().find("dt"), std::string::npos);
  // The same model at the chosen step stays stable for as long.
  solver::Simulation sim_ok(standing(1.0));
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(sim_ok.step()) << sim_ok.instability();
}

TEST(TimeStep, HeavyDashpotsShortenTheStepAndStayStable) {
  // ζ = 0.9 on every spring: the damped limit ω·Δt < 2(√(1+ζ²) − ζ), with ω ≤ sqrt(2Σk/m) and
  // a mode's ζ up to 2× a spring's, gives Δt = √2·(√(1+4ζ²) − 2ζ)·sqrt(m/Σk) < 0.5·sqrt(m/Σk).
  const double r = 0.005, kn = 2e7, ks = 5e6, zeta = 0.9;
  solver::Material mat = fixtures::stiff_material(kn, ks);
  mat.dashpot_ratio = zeta;
  solver::Model m = fixtures::lattice(20, 10, r, 2.0 * r, mat);
  const int ground = m.assembly.support_index("ground");
  for (int i = 0; i < 20; ++i) m.assembly.support[i] = ground;
  m.loads.gravity = 9.81;
  solver::Simulation sim(std::move(m));
  // Interior disc: 6 bonds, each counted with its element spring in parallel (both kn + ks).
  const double k_sum = 6.0 * 2.0 * (kn + ks);
  const double expected = std::sqrt(2.0) * (std::sqrt(1.0 + 4.0 * zeta * zeta) - 2.0 * zeta) *
                          std::sqrt(sim.discs().mass[30] / k_sum);
  EXPECT_NEAR(sim.dt() / expected, 1.0, 1e-12);
  EXPECT_NE(sim.time_step().criterion.find("dashpots"), std::string::npos) << sim.time_step().criterion;
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(sim.step()) << sim.instability();
  EXPECT_LT(sim.observe().kinetic_energy, 1e-6);  // settled: no growing oscillation
}
