// Loads of eq. 8–9 as the integrator feels them: gravity ramped over T, and a superimposed mass
// (floor slab, deck) that weighs on the supports.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

// Under g(t) = g·t/T a free disc falls z0 − g·t³/(6T) until T. Velocity Verlet integrates a
// linear force with a position error of h³·g/(6T) per step: (h/T)² = 1e-6 of the fall at T.
TEST(Loads, GravityRampGivesTheCubicFall) {
  const double g = 9.80665, ramp = 0.1;
  solver::Model model;
  model.assembly.add(0.0, 10.0, 0.01, model.assembly.division_index("ball"));
  model.materials = {fixtures::stiff_material(1e6, 1e5)};
  model.loads.gravity = g;
  model.loads.gravity_ramp = ramp;
  model.settings.dt = ramp / 1000.0;
  solver::Simulation sim(std::move(model));
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(sim.step());
  const double fall = 10.0 - sim.discs().kin[0].z, expected = g * ramp * ramp / 6.0;
  EXPECT_NEAR(fall / expected, 1.0, 1e-5);
  EXPECT_NEAR(sim.discs().kin[0].vz / (-0.5 * g * ramp), 1.0, 1e-9);  // trapezoid rule: exact
  // After the ramp, full g: the velocity gains g·t more.
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(sim.step());
  EXPECT_NEAR(sim.discs().kin[0].vz / (-0.5 * g * ramp - g * ramp), 1.0, 1e-9);
}

// A lattice block with extra mass on its top row, on ground supports: once gravity has settled
// (ramped over 50 ms, dashpots ζ = 0.3 on a block whose lowest mode is ~10³ Hz), the ground
// carries the whole weight. The block's own mass is ρ·t per area (the disc density is ρ/φ with
// φ = π/(2√3) for this lattice): ρ·t·2√3·r² per disc. The supports' vertical force sums to
// −(M + M_added)·g.
TEST(Loads, AddedMassWeighsOnTheSupports) {
  const double g = 9.80665, r = 0.005;
  solver::Material mat = fixtures::stiff_material(1e8, 4e7);
  mat.dashpot_ratio = 0.3;
  mat.packing_fraction = std::numbers::pi / (2.0 * std::sqrt(3.0));
  solver::Model model = fixtures::block_on_ground(6, 6, r, mat);
  model.loads.gravity = g;
  model.loads.gravity_ramp = 0.05;
  const auto& a = model.assembly;
  double top = -1.0;
  for (double z : a.z) top = std::max(top, z);
  model.added_mass.assign(a.size(), 0.0);
  double added = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.z[k] > top - 0.5 * r) { model.added_mass[k] = 0.2; added += 0.2; }
  solver::Simulation sim(std::move(model));
  const double own = mat.density * 0.1 * 36 * 2.0 * std::sqrt(3.0) * r * r;  // 6 × 6 free discs, t = 0.1 m
  ASSERT_GT(added, own);  // the added mass dominates: leaving it out cannot pass
  while (sim.time() < 0.1) ASSERT_TRUE(sim.step()) << sim.instability();
  double reaction = 0.0;
  for (std::size_t k = 0; k < sim.discs().size(); ++k)
    if (sim.discs().support[k] != 0) reaction += sim.discs().fz[k];
  // The residual vibration after 50 ms at ζ = 0.3 is far below 1e-3 of the weight.
  EXPECT_NEAR(reaction / (-(own + added) * g), 1.0, 1e-3);
}
