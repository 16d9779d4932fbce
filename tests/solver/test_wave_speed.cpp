// P-wave speed along a triangular-lattice bar. docs/calibration.md: E·t = 2√3·kn(kn+ks)/(3kn+ks)
// and ρ·t = m/(√3/2·d²), so c² = 3kn(kn+ks)/(3kn+ks)·d²/m, which is the chain relation
// c = d·sqrt(kn/m) when ks = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

// Left end pushed at a constant small velocity; arrival = first time the x-velocity of the
// bar's middle row reaches half the pushing velocity at each station.
double measured_speed(double kn, double ks, double* spacing, double* mass) {
  const double r = 0.005, d = 2.04 * r, v = 1e-4;  // gap: contacts never touch
  const int nx = 420, nz = 5;
  solver::Material mat = fixtures::stiff_material(kn, ks);
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("bar");
  const int piston = a.support_index("piston");
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      a.add(d * (i + 0.5 * (k % 2)), d * std::sqrt(3.0) / 2.0 * k, r, div, i == 0 ? piston : 0);
  model.materials = {mat};
  model.loads.gravity = 0.0;
  model.loads.supports = {{solver::SupportMotion::Kind::constant_velocity, v, 0.0}};
  model.settings.dt_factor = 0.5;
  solver::Simulation sim(std::move(model));
  const int row = nz / 2;
  const int s1 = row * nx + 100, s2 = row * nx + 300;
  double t1 = -1.0, t2 = -1.0;
  const auto& disc = sim.discs();
  const double x1 = disc.kin[s1].x, x2 = disc.kin[s2].x;  // at t = 0
  while (t2 < 0.0 && sim.steps() < 2'000'000) {
    EXPECT_TRUE(sim.step());
    if (t1 < 0.0 && disc.kin[s1].vx >= 0.5 * v) t1 = sim.time();
    if (t2 < 0.0 && disc.kin[s2].vx >= 0.5 * v) t2 = sim.time();
  }
  *spacing = d;
  *mass = disc.mass[s1];
  return (x2 - x1) / (t2 - t1);
}

}  // namespace

TEST(WaveSpeed, ChainRelationWhenNoShearSprings) {
  double d = 0, m = 0;
  const double kn = 1e7;
  const double c = measured_speed(kn, 0.0, &d, &m);
  // Front timing at the half-amplitude point is accurate to a few steps over 200 spacings;
  // the dispersion of a step front widens it as n^(1/3) but keeps its midpoint: 2% is ample.
  EXPECT_NEAR(c / (d * std::sqrt(kn / m)), 1.0, 0.02);
}

TEST(WaveSpeed, LatticeRelationWithShearSprings) {
  double d = 0, m = 0;
  const double kn = 1e7, ks = kn / 3.0;
  const double c = measured_speed(kn, ks, &d, &m);
  const double analytic = d * std::sqrt(3.0 * kn * (kn + ks) / (3.0 * kn + ks) / m);
  EXPECT_NEAR(c / analytic, 1.0, 0.02);
}
