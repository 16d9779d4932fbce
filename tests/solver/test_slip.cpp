// A bonded block on a plane of fixed discs tilted by θ slides if and only if tan θ > μ_c.
// The tilt is applied by turning gravity: g·cos θ normal to the plane, g·sin θ along it as a
// constant body acceleration (eq. 8–9), which is the same mechanics with an untilted mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

double slide_distance(double theta, double mu) {
  const double r = 0.005, g = 9.80665;
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int plane = a.division_index("plane");
  const int block = a.division_index("block");
  const int ground = a.support_index("ground");
  // The plane: overlapping discs (one rigid support group, so they never push each other),
  // spaced r/16: its bumps tilt the contact normals by at most asin((r/32)/(1.25 r)) = 1.4°,
  // a geometric friction of ±0.025 on top of μ_c.
  const double rp = r / 4.0, s = r / 16.0;
  const int plane_discs = 560;
  for (int i = 0; i < plane_discs; ++i) a.add(-0.02 + s * i, 0.0, rp, plane, ground);
  // Block: two bonded rows; each bottom disc sits above a plane disc, touching it.
  const double z0 = r + rp;
  for (int i = 0; i < 8; ++i) a.add(2.0 * r * i, z0, r, block);
  for (int i = 0; i < 7; ++i) a.add(2.0 * r * i + r, z0 + std::sqrt(3.0) * r, r, block);
  solver::Material m = fixtures::stiff_material(1e7, 1e7);
  m.contact_friction = mu;
  m.dashpot_ratio = 0.3;
  model.materials = {m, m};  // plane and block: no joint, so only element springs act between them
  model.loads.gravity = g * std::cos(theta);
  model.loads.ground.apply = solver::MotionApply::body;
  model.loads.ground.x.dt = 1.0;
  // Body load is −m·a_g: a_g = −g·sin θ pushes the block towards +x, down the slope.
  model.loads.ground.x.acc.assign(10, -g * std::sin(theta));
  model.loads.ground.x.vel.assign(10, 0.0);
  model.loads.ground.x.disp.assign(10, 0.0);
  solver::Simulation sim(std::move(model));
  const double x_start = sim.discs().kin[plane_discs].x;
  while (sim.time() < 0.2) EXPECT_TRUE(sim.step());
  return sim.discs().kin[plane_discs].x - x_start;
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
