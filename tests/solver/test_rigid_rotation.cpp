// The tangential kinematics of a pair whose discs do not touch (a pore-spring across a gap, eq. 3
// allows D up to α·(r_i + r_j), and the calibrated random packings use α = 1.5): the shear acts
// at the middle of the gap (YADE's ScGeom contact point), so a bonded body that turns rigidly
// strains no spring and a free body keeps its angular momentum (solver/laws/relative_motion.hpp).
// With the shear taken at each disc's rim instead, a turning pair shears its spring by
// Ω·(D − r_i − r_j) per second and the pair's moments do not balance the couple of its forces:
// a rocking pier was held up by that spurious torque (issue 14's pushover, 4.5× its strength).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

// Angular momentum of the free discs about the origin: Σ m (x v_z − z v_x) + I ω.
double angular_momentum(const solver::Simulation& sim) {
  const auto& d = sim.discs();
  double l = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const auto& q = d.kin[k];
    l += d.mass[k] * (q.x * q.vz - q.z * q.vx) + 0.5 * d.mass[k] * q.radius * q.radius * q.omega;
  }
  return l;
}

}  // namespace

// Two discs bonded across a gap of 40 % of their radii (D = 1.4·2r, within α = 1.5), set turning
// as one rigid body at Ω about their centre. Nothing strains the spring, so after a quarter turn
// its shear is zero to round-off and the pair still turns at Ω; with rim arms the spring would
// shear by k_s·Ω·(D − 2r)·t and brake the spin.
TEST(RigidRotation, BondedPairAcrossAGapTurnsWithoutStrain) {
  const double r = 0.005, gap = 0.8 * r, D = 2.0 * r + gap, omega = 20.0;
  solver::Material mat = fixtures::stiff_material(1e7, 4e6);
  mat.alpha = 1.5;
  mat.kn_contact = 0.0;
  mat.ks_contact = 0.0;
  solver::Model model = fixtures::two_discs(r, D, mat, mat, true);
  model.settings.dt = 2e-6;
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  // Rigid rotation about the midpoint: v = Ω × (x − c), every disc spinning at Ω.
  for (int k = 0; k < 2; ++k) {
    const double rel = d.kin[k].x - 0.5 * D;
    d.kin[k].vz = omega * rel;
    d.kin[k].omega = omega;
  }
  const double l0 = angular_momentum(sim);
  const int steps = static_cast<int>(0.5 * std::acos(-1.0) / omega / 2e-6);  // a quarter turn
  double worst_shear = 0.0;
  for (int s = 0; s < steps; ++s) {
    ASSERT_TRUE(sim.step());
    worst_shear = std::max(worst_shear, std::abs(sim.bonds().shear_force[0]));
  }
  // A rim-arm spring reaches k_s·Ω·gap·(quarter turn time) ≈ 4e6·20·0.004·0.079 ≈ 25 kN. What is
  // left is physical: the centripetal force (m·Ω²·D/2 ≈ 0.05 N) stretches the spring by 5 nm, the
  // orbit then turns ~1e-6 slower than the spins, and that shears it by ~4e-5 N (measured 4.6e-5).
  EXPECT_LT(worst_shear, 1e-3);
  EXPECT_NEAR(d.kin[0].omega / omega, 1.0, 1e-6);
  EXPECT_NEAR(angular_momentum(sim) / l0, 1.0, 1e-9);
}

// A free, bonded, unequal pair across a gap, given an arbitrary push and spins: the spring's
// forces and moments are internal, so the angular momentum about the origin stays what it was
// (velocity Verlet conserves it exactly for central forces; the shear's couple must be balanced by
// the moments it puts on the discs, which it is only with arms that add up to D).
TEST(RigidRotation, FreeBondedPairKeepsItsAngularMomentum) {
  solver::Material mat = fixtures::stiff_material(1e7, 4e6);
  mat.alpha = 1.5;
  mat.kn_contact = 0.0;
  mat.ks_contact = 0.0;
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("pair");
  a.add(0.0, 0.0, 0.004, div);
  a.add(0.0155, 0.002, 0.007, div);  // D = 15.6 mm, r_i + r_j = 11 mm
  model.materials = {mat};
  model.loads.gravity = 0.0;
  model.settings.dt = 1e-6;
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = 0.1; d.kin[0].vz = -0.3; d.kin[0].omega = 40.0;
  d.kin[1].vx = -0.05; d.kin[1].vz = 0.2; d.kin[1].omega = -15.0;
  const double l0 = angular_momentum(sim);
  double peak_shear = 0.0;
  for (int s = 0; s < 20000; ++s) {
    ASSERT_TRUE(sim.step());
    peak_shear = std::max(peak_shear, std::abs(sim.bonds().shear_force[0]));
  }
  ASSERT_GT(peak_shear, 1.0);  // the spring did shear: the test exercises the moments
  // The velocities are half a step off the positions (velocity Verlet): the sum drifts by O(Δt²)
  // of the oscillation, measured ~1e-8 relative; a rim-arm couple misses by ~10 %.
  EXPECT_NEAR(angular_momentum(sim) / l0, 1.0, 1e-5);
}
