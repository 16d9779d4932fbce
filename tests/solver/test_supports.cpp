// Earthquake input (paper §2(4)): prescribed motion of the supporting `ground` discs, or an
// inertial body force −m·a_g on every free disc (eq. 8–9). Watched on a stiff bonded block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

// A 6 × 6 block, k = 1e9 N/m: its lowest mode is above 2·10³ Hz (ω ≈ sqrt(k/m)·π/(2·6) ≈ 6·10⁴
// rad/s), 200 times the 10 Hz input, so it follows the ground as a rigid body to
// (f/f_1)² ≈ 3·10⁻⁵; the dashpots (ζ = 0.2) take out the start-up transient.
constexpr double kR = 0.005, kA = 2.0, kF = 10.0;  // amplitude [m/s²], frequency [Hz]

solver::Material stiff() {
  solver::Material mat = fixtures::stiff_material(1e9, 4e8);
  mat.dashpot_ratio = 0.2;
  return mat;
}

// The stiff block on ground supports that follow the sine sampled at record_dt.
solver::Model driven_block(double record_dt) {
  solver::Model model = fixtures::block_on_ground(6, 6, kR, stiff());
  model.loads.ground.apply = solver::MotionApply::support;
  model.loads.ground.x = fixtures::sine_motion(kA, kF, record_dt, 0.2);
  return model;
}

}  // namespace

TEST(Supports, GroundDiscsFollowThePrescribedDisplacementExactly) {
  solver::Model model = driven_block(1e-4);
  const solver::SampledMotion motion = model.loads.ground.x;
  solver::Simulation sim(std::move(model));
  const auto x0 = sim.initial_positions();
  const auto& d = sim.discs();
  double largest = 0.0;
  while (sim.time() < 0.1) {
    ASSERT_TRUE(sim.step()) << sim.instability();
    for (std::size_t k = 0; k < d.size(); ++k) {
      if (d.support[k] == 0) continue;
      // Set, not integrated: equal to the record's displacement but for the rounding of t.
      ASSERT_NEAR(d.kin[k].x, x0[k][0] + motion.disp_at(sim.time()), 1e-15) << "disc " << k << " t " << sim.time();
      ASSERT_EQ(d.kin[k].z, x0[k][1]);
      largest = std::max(largest, std::abs(d.kin[k].x - x0[k][0]));
    }
  }
  EXPECT_GT(largest, 1e-3);  // the ground did move: A/ω·t reaches 3 mm by 0.1 s
}

// A rigid block carried by the ground needs the force M·a_g (Newton): the base shear, the
// force the structure exerts on the ground (docs/output.md), is −M·a_g(t).
TEST(Supports, BaseShearOfARigidBlockIsMassTimesGroundAcceleration) {
  // Sampled at 1 ms, as `mdem run` prepares records, ~2000 steps per sample: between samples
  // the ground follows the cubic u(t) of the record's linear acceleration. (With u linear
  // between samples the base was jolted at every sample and this was off by 15%.)
  solver::Model model = driven_block(1e-3);
  const solver::SampledMotion motion = model.loads.ground.x;
  solver::Simulation sim(std::move(model));
  double mass = 0.0;
  for (std::size_t k = 0; k < sim.discs().size(); ++k)
    if (sim.discs().support[k] == 0) mass += sim.discs().mass[k];
  double worst = 0.0;
  while (sim.time() < 0.15) {
    ASSERT_TRUE(sim.step()) << sim.instability();
    if (sim.time() < 0.05) continue;  // half a period for the start-up transient to die
    const double expected = -mass * motion.acc_at(sim.time());
    worst = std::max(worst, std::abs(sim.observe().base_shear - expected));
  }
  // Within 0.1% of the peak M·A: the block's flexibility gives (f/f_1)² ≈ 3·10⁻⁵ and what is
  // left of the start-up transient about 10⁻⁴ (measured: 1.1·10⁻⁴).
  EXPECT_LT(worst, 1e-3 * mass * kA);
}

// With the motion applied as a body load instead, a free block accelerates at −a_g: its velocity
// is −v_g(t), as it would be seen from the moving ground.
TEST(Supports, BodyLoadAcceleratesAFreeBlockAtMinusGroundAcceleration) {
  solver::Model model = fixtures::lattice(6, 6, kR, 2.0 * kR, stiff());
  model.loads.ground.apply = solver::MotionApply::body;
  model.loads.ground.x = fixtures::sine_motion(kA, kF, 1e-4, 0.2);
  const solver::SampledMotion motion = model.loads.ground.x;
  solver::Simulation sim(std::move(model));
  double worst = 0.0, peak = 0.0;
  while (sim.time() < 0.1) {
    ASSERT_TRUE(sim.step()) << sim.instability();
    double p = 0.0, m = 0.0;
    for (std::size_t k = 0; k < sim.discs().size(); ++k) {
      p += sim.discs().mass[k] * sim.discs().kin[k].vx;
      m += sim.discs().mass[k];
    }
    worst = std::max(worst, std::abs(p / m + motion.vel_at(sim.time())));
    peak = std::max(peak, std::abs(motion.vel_at(sim.time())));
  }
  // The same force on every disc: the centre of mass integrates the record's a(t), linear
  // between samples, by the trapezoid rule, whose error on a linear a is zero but where a step
  // straddles a sample: (Δt/Δt_rec)·(a jump in slope)·Δt² ≈ 10⁻¹⁰ of the peak per sample.
  EXPECT_GT(peak, 0.05);
  EXPECT_LT(worst, 1e-7 * peak);
}
