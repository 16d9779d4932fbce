// An element spring's tangential force is history (Cundall): it must survive every rebuild of
// the Verlet list, or a block held by friction creeps each time the list is rebuilt.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

// The block of fixtures::block_on_plane at half the friction angle sticks: its 8 contacts carry
// M·g·sin θ in tangential springs, an elastic shift u_s = M·g·sin θ/(8·k_s) ≈ 7·10⁻⁹ m. A disc
// falling freely far away moves more than half the skin (0.5 mm) every few ms, so the whole
// list is rebuilt hundreds of times. Were the history lost at a rebuild, the block would slide
// by about u_s before the springs took the load again, every time.
TEST(ContactHistory, TangentialForceSurvivesNeighbourRebuilds) {
  const double mu = 0.4, theta = 0.5 * std::atan(mu), g = 9.80665, r = 0.005;
  solver::Model model = fixtures::block_on_plane(theta, mu, r);
  auto& a = model.assembly;
  a.add(0.5, 0.5, r, a.division_index("faller"));
  model.materials.push_back(model.materials[0]);
  solver::Simulation sim(std::move(model));
  const auto block = static_cast<std::size_t>(fixtures::kPlaneDiscs);
  double mass = 0.0;
  for (std::size_t k = block; k < block + 15; ++k) mass += sim.discs().mass[k];
  const double u_s = mass * g * std::sin(theta) / (8.0 * 1e7);
  while (sim.time() < 0.02) ASSERT_TRUE(sim.step());  // settled: dashpots ζ = 0.3 at ~3 kHz
  const double x_settled = sim.discs().kin[block].x;
  const int64_t rebuilds_settled = sim.neighbour_rebuilds();
  while (sim.time() < 0.25) ASSERT_TRUE(sim.step()) << sim.instability();
  const int64_t rebuilds = sim.neighbour_rebuilds() - rebuilds_settled;
  ASSERT_GT(rebuilds, 100);
  // Kept history: the block stays put (the creep a lost history gives is rebuilds·u_s ≈ 10⁻⁶ m).
  EXPECT_LT(std::abs(sim.discs().kin[block].x - x_settled), 0.1 * u_s) << rebuilds << " rebuilds";
}
