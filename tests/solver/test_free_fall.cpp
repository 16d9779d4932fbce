// Free fall under gravity: z(t) = z0 − g t²/2. Velocity Verlet is exact for a constant force,
// so only round-off separates the two.
#include <gtest/gtest.h>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

TEST(FreeFall, MatchesParabola) {
  solver::Model model;
  model.assembly.add(0.0, 10.0, 0.01, model.assembly.division_index("ball"));
  model.materials = {fixtures::stiff_material(1e6, 1e5)};
  model.loads.gravity = 9.80665;
  model.settings.dt = 1e-3;
  solver::Simulation sim(std::move(model));
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(sim.step()) << sim.instability();
  const double t = sim.time();
  ASSERT_NEAR(t, 1.0, 1e-12);
  const double expected = 10.0 - 0.5 * 9.80665 * t * t;
  // 1000 additions of O(10) numbers: round-off below 1e-12 relative.
  EXPECT_NEAR(sim.discs().kin[0].z, expected, 1e-10);
  EXPECT_NEAR(sim.discs().kin[0].vz, -9.80665 * t, 1e-10);
  EXPECT_DOUBLE_EQ(sim.discs().kin[0].x, 0.0);
}
