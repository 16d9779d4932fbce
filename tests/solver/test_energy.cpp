// Without damping and breaking, total energy (kinetic + rotational + spring) is conserved.
#include <gtest/gtest.h>

#include <random>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

TEST(Energy, ConservedWithoutDamping) {
  const double r = 0.005;
  // 40 × 25 = 1000 discs, 2% gaps: pore-springs (normal + tangential + rotation) carry everything.
  solver::Model model = fixtures::lattice(40, 25, r, 2.04 * r, fixtures::stiff_material(1e7, 3e6));
  model.settings.dt_factor = 0.5;
  solver::Simulation sim(std::move(model));
  auto& d = const_cast<solver::Discs&>(sim.discs());
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < d.size(); ++k) {
    d.kin[k].vx = 1e-3 * u(rng);
    d.kin[k].vz = 1e-3 * u(rng);
    d.kin[k].omega = 1e-3 / r * u(rng);
  }
  auto energy = [&] {
    const auto o = sim.observe();
    return o.kinetic_energy + o.strain_energy;
  };
  // Velocity Verlet conserves a shadow energy: the measured one oscillates by O((ωΔt)²)
  // without drifting. Compare means over windows of 1000 steps at the start and the end.
  auto window_mean = [&] {
    double sum = 0.0;
    for (int k = 0; k < 1000; ++k) {
      EXPECT_TRUE(sim.step());
      sum += energy();
    }
    return sum / 1000.0;
  };
  const double e0 = window_mean();
  for (int k = 0; k < 98'000; ++k) ASSERT_TRUE(sim.step());
  const double e1 = window_mean();
  EXPECT_GT(e0, 0.0);
  EXPECT_LT(std::abs(e1 - e0) / e0, 1e-3);
  EXPECT_EQ(sim.cracks().size(), 0u);
}
