// A bonded block on a plane of fixed discs tilted by θ slides if and only if tan θ > μ_c
// (fixtures::block_on_plane: the tilt is gravity turned, the same mechanics with an untilted mesh).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/laws/contact_spring.hpp"
#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

double slide_distance(double theta, double mu) {
  solver::Model model = fixtures::block_on_plane(theta, mu);
  solver::Simulation sim(std::move(model));
  const double x_start = sim.discs().kin[fixtures::kPlaneDiscs].x;
  while (sim.time() < 0.2) EXPECT_TRUE(sim.step());
  return sim.discs().kin[fixtures::kPlaneDiscs].x - x_start;
}

}  // namespace

TEST(CoulombSlip, SlidesOnlyAboveFrictionAngle) {
  const double mu = 0.4, phi = std::atan(mu);
  // Below the friction angle only the elastic shear of the contacts moves the block:
  // F/k_s per contact ≈ m g sin θ/(16 k_s) ≈ 1e-8 m. Above it, it accelerates at
  // g(sin θ − μ cos θ): ≈ 1.0 m/s² at 1.25 φ, i.e. ≈ 2 cm in 0.2 s.
  const double stick = slide_distance(0.9 * phi, mu);
  const double slide = slide_distance(1.25 * phi, mu);
  EXPECT_LT(std::abs(stick), 1e-5);
  const double g = 9.80665, theta = 1.25 * phi;
  const double expected = 0.5 * g * (std::sin(theta) - mu * std::cos(theta)) * 0.2 * 0.2;
  // The plane's bumps add ±0.025 to μ locally (±20% of sin θ − μ cos θ) but average out
  // over the 20 mm of travel; measured within 1%, so 10% is a safe bound.
  EXPECT_NEAR(slide / expected, 1.0, 0.10);
}

// A sliding contact transmits at most μ_c·F_n, its dashpot included (no viscous drag while it
// slips); sticking, the dashpot adds to the spring.
TEST(CoulombSlip, SlidingContactTransmitsAtMostItsFrictionDashpotIncluded) {
  solver::PairParams p{};
  p.kn_contact = 1e7; p.ks_contact = 1e6; p.contact_friction = 0.4; p.dashpot_ratio = 0.5;
  const double mred = 0.01, h = 1e-6, overlap = 1e-6;  // F_n = 10 N
  const solver::laws::PairMotion sliding{0.01, 1.0, 0.0, 0.0, 1.0};
  const auto r = solver::laws::contact_force(p, sliding, mred, h, overlap, 0.0);
  EXPECT_NEAR(r.normal, -10.0, 1e-12);
  EXPECT_NEAR(r.shear, 4.0, 1e-12);
  const solver::laws::PairMotion creeping{0.01, 1.0, 0.0, 0.0, 1e-4};
  const auto s = solver::laws::contact_force(p, creeping, mred, h, overlap, 0.0);
  EXPECT_NEAR(s.shear, 1e6 * 1e-4 * h + 2.0 * 0.5 * std::sqrt(mred * 1e6) * 1e-4, 1e-12);
}
