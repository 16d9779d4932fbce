// Two bonded discs: axial oscillation period against T = 2π·sqrt(m_red/k).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

TEST(TwoDiscs, AxialPeriodMatchesAnalytic) {
  const double r = 0.005, kn = 1e7;
  solver::Material mat = fixtures::stiff_material(kn, 0.0);
  mat.alpha = 1.2;
  solver::Model model;
  model.assembly.thickness = 0.1;
  const int div = model.assembly.division_index("pair");
  // A 10% gap: the element springs never touch at this amplitude, only the pore-spring acts.
  model.assembly.add(0.0, 0.0, r, div);
  model.assembly.add(2.2 * r, 0.0, r, div);
  model.materials = {mat};
  model.loads.gravity = 0.0;
  model.settings.dt_factor = 0.2;  // ω·Δt ≈ 0.14: phase error (ωΔt)²/24 ≈ 8e-4 of a period
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  // Start the pair moving apart symmetrically.
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = -0.01;
  d.kin[1].vx = 0.01;
  const double m = d.mass[0];
  const double analytic = 2.0 * std::numbers::pi * std::sqrt(0.5 * m / kn);
  // Upward zero crossings of the stretch, with linear interpolation between steps.
  std::vector<double> crossings;
  double prev = 0.0;
  while (crossings.size() < 21 && sim.steps() < 2'000'000) {
    ASSERT_TRUE(sim.step());
    const double stretch = (d.kin[1].x - d.kin[0].x) - 2.2 * r;
    if (prev < 0.0 && stretch >= 0.0)
      crossings.push_back(sim.time() - sim.dt() * stretch / (stretch - prev));
    prev = stretch;
  }
  ASSERT_EQ(crossings.size(), 21u);
  const double measured = (crossings.back() - crossings.front()) / 20.0;
  // Leapfrog lengthens the period by (ωΔt)²/24 ≈ 8e-4 here; the issue asks for 0.5%.
  EXPECT_NEAR(measured / analytic, 1.0, 5e-3);
}

// The twist mode of two bonded discs 0.2 r apart: both spin the same way and move apart sideways.
// The shear acts at the middle of the gap, ℓ = r + g/2 = 1.1 r from each centre
// (laws/relative_motion.hpp). With the tangential slip s = (z_j − z_i) − ℓ(φ_i + φ_j) and the
// moment ℓ·F_t on both discs, m z_i'' = k_s s = −m z_j'', I φ'' = ℓ k_s s (I = m r²/2) give
// s'' = −(2/m + 2ℓ²/I)·k_s·s = −(2 + 4ℓ²/r²)·k_s/m · s: T = 2π·sqrt(m/((2 + 4·1.21)·k_s)). With the
// arm at the rim (ℓ = r) it would be 4.5% longer; without the rotation in v_t, 2.6 times longer;
// with the moment's sign reversed, s would grow without bound.
TEST(TwoDiscs, TwistPeriodMatchesAnalytic) {
  const double r = 0.005, ks = 4e6;
  solver::Material mat = fixtures::stiff_material(1e7, ks);
  mat.alpha = 1.2;
  mat.kn_contact = mat.ks_contact = 0.0;
  solver::Model model = fixtures::two_discs(r, 2.2 * r, mat, mat, true);
  model.settings.dt_factor = 0.2;
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].omega = d.kin[1].omega = 0.1;  // rad/s: a slip rate of 2·r·ω = 1 mm/s
  const double arm = 1.1 * r;
  const double m = d.mass[0], analytic = 2.0 * std::numbers::pi * std::sqrt(m / ((2.0 + 4.0 * arm * arm / (r * r)) * ks));
  std::vector<double> crossings;
  double prev = 0.0;
  while (crossings.size() < 21 && sim.steps() < 2'000'000) {
    ASSERT_TRUE(sim.step());
    const double slip = d.kin[1].z - d.kin[0].z - arm * (d.phi[0] + d.phi[1]);
    if (prev < 0.0 && slip >= 0.0) crossings.push_back(sim.time() - sim.dt() * slip / (slip - prev));
    prev = slip;
  }
  ASSERT_EQ(crossings.size(), 21u);
  // ω_twist·Δt ≈ 0.13 at a fifth of the automatic step: leapfrog's period error (ωΔt)²/24 ≈ 7e-4
  // (at the full step, ωΔt ≈ 0.66 and the period came out 1.8% short, as (ωΔt)²/24 says);
  // 0.5% covers it and is far from the 4.5% of a rim arm.
  EXPECT_NEAR((crossings.back() - crossings.front()) / 20.0 / analytic, 1.0, 5e-3);
}
