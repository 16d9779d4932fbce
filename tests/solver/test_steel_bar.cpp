// The reinforcing bar law (solver/laws/steel_bar.hpp, docs/method.md "Reinforcement"), watched in
// the motion the integrator produces: a single bar pulled to rupture, its force at the pulled end
// against the grade's stress–strain curve written here from the grade's definition (E_s, f_y,
// f_u, ε_u), not by calling the law; and the pair table that puts a bar only between two discs
// of a bar's division.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/laws/steel_bar.hpp"
#include "solver/pair_params.hpp"
#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

// B500B: E 200 GPa, f_y 500 MPa, f_u/f_y 1.08, ε_u 5 %.
constexpr double kE = 200e9, kFy = 500e6, kFu = 540e6, kEpsU = 0.05;
constexpr double kEpsY = kFy / kE;

// The grade's monotonic curve: elastic to f_y, straight hardening to f_u at ε_u.
double grade_stress(double eps) {
  if (eps <= kEpsY) return kE * eps;
  return kFy + (kFu - kFy) * (eps - kEpsY) / (kEpsU - kEpsY);
}

solver::Material bar_only(double area) {
  solver::Material m = fixtures::stiff_material(0.0, 0.0);  // no concrete: the bar alone
  m.density = 7850.0;
  m.beta = 1e9;
  m.bar_area = area;
  m.bar_modulus = kE;
  m.bar_yield = kFy;
  m.bar_hardening = (kFu - kFy) / (kEpsU - kEpsY);
  m.bar_rupture_strain = kEpsU;
  m.dashpot_ratio = 0.2;
  return m;
}

// A straight bar of `links` springs between discs of radius r, touching: the first disc held, the
// last pulled along the bar at v.
solver::Model pulled_bar(int links, double r, double area, double v) {
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("rebar");
  a.add(0.0, 0.0, r, div, a.support_index("anchor"));
  for (int k = 1; k < links; ++k) a.add(2.0 * r * k, 0.0, r, div);
  a.add(2.0 * r * links, 0.0, r, div, a.support_index("pull"));
  model.materials = {bar_only(area)};
  model.loads.gravity = 0.0;
  model.loads.supports = {{}, {solver::SupportMotion::Kind::constant_velocity, v, 0.0}};
  return model;
}

}  // namespace

// One Ø20 bar, four links, pulled at a strain rate of 0.5 /s (quasi-static: the bar's first mode
// is ~10⁴ times faster). The pull's reaction over the bar's nominal area against the grade at the
// overall strain: within 2 % on every stage (elastic, just past yield, hardening, near f_u), and
// it ruptures at ε_u within 2 %. A law that stayed elastic past f_y reads 2ε_y·E = 2 f_y at
// 2ε_y; one that never ruptured carries past 5.1 %.
TEST(SteelBar, SingleBarYieldsHardensAndRupturesAtItsGrade) {
  const int links = 4;
  const double r = 0.01, area = std::acos(-1.0) * 0.01 * 0.01, length = 2.0 * r * links, rate = 0.5;
  solver::Simulation sim(pulled_bar(links, r, area, rate * length));
  ASSERT_EQ(sim.bonds().size(), static_cast<std::size_t>(links));
  const auto& d = sim.discs();
  const std::size_t pulled = static_cast<std::size_t>(links);
  std::vector<double> checked;
  double rupture_strain = 0.0, peak = 0.0;
  for (const double at : {0.5 * kEpsY, 1.2 * kEpsY, 3.0 * kEpsY, 0.01, 0.03, 0.049}) {
    while ((d.kin[pulled].x - length) / length < at) ASSERT_TRUE(sim.step());
    const double eps = (d.kin[pulled].x - length) / length;
    const double sigma = -d.fx[pulled] / area;  // the bar pulls the pulled end back
    peak = std::max(peak, sigma);
    EXPECT_NEAR(sigma / grade_stress(eps), 1.0, 0.02) << "at strain " << eps;
    checked.push_back(eps);
  }
  while (rupture_strain == 0.0 && (d.kin[pulled].x - length) / length < 0.06) {
    ASSERT_TRUE(sim.step());
    if (std::abs(d.fx[pulled]) < 1e-3 * kFy * area) rupture_strain = (d.kin[pulled].x - length) / length;
  }
  EXPECT_NEAR(rupture_strain / kEpsU, 1.0, 0.02);
  EXPECT_NEAR(peak / kFu, 1.0, 0.02);
}

// Two free discs fly apart on one bar hard enough to yield it to ~1 % strain, stop and spring back.
// The integrator keeps the bar's plastic strain, so the rebound is elastic: the pair oscillates
// between the largest stretch u_max and u_max − 2·F_max/k (k = E_s·A_s/L, F_max the bar force at
// u_max), no lower. A bar that forgot its plastic strain each step would come back along its
// loading curve and swing into compression, ~u_max below zero. Δt is 1/900 of the bar's period:
// the extremes are sampled to ~1e-5 of u_max, well within the 1 % allowed.
TEST(SteelBar, YieldedBarSpringsBackElasticallyAboutItsPermanentSet) {
  const double r = 0.01, area = std::acos(-1.0) * 0.01 * 0.01, rest = 2.0 * r, v0 = 20.0;
  solver::Material mat = bar_only(area);
  mat.dashpot_ratio = 0.0;
  solver::Model model = fixtures::two_discs(r, rest, mat, mat, true);
  model.settings.dt = 1e-8;
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = -0.5 * v0;
  d.kin[1].vx = 0.5 * v0;
  const double k = kE * area / rest;
  auto stretch = [&] { return d.kin[1].x - d.kin[0].x - rest; };
  double u_max = 0.0, f_max = 0.0;
  while (d.kin[1].vx - d.kin[0].vx > 0.0) {
    ASSERT_TRUE(sim.step());
    if (stretch() > u_max) { u_max = stretch(); f_max = -d.fx[1]; }
  }
  ASSERT_GT(u_max / rest, 3.0 * kEpsY);  // well past yield
  double u_min = u_max;
  for (int s = 0; s < 3000; ++s) {  // more than one period of the elastic rebound
    ASSERT_TRUE(sim.step());
    u_min = std::min(u_min, stretch());
  }
  EXPECT_NEAR((u_max - u_min) / (2.0 * f_max / k), 1.0, 0.01);
  EXPECT_GT(u_min, 0.0);
}

// A bar across a line of centres is a dowel: one disc held, the other moved sideways at 1 mm/s
// (both prescribed, so neither turns). The transverse reaction is 12·E_s·I_s/L³ times the offset
// (a fixed-ended beam of the link's length), up to the bars' plastic shear A_s·f_y/√3, where it
// stays. Values from those definitions; the link turns by at most 0.3 mm / 20 mm, so the normal's
// turn changes the transverse component by < 1e-4 (cos) and adds the axial force's share, which
// is second order in that angle.
TEST(SteelBar, DowelActsAcrossTheBarUpToItsPlasticShear) {
  const double r = 0.01, d = 0.02, area = std::acos(-1.0) * d * d / 4.0, inertia = std::acos(-1.0) * std::pow(d, 4) / 64.0;
  solver::Material mat = bar_only(area);
  mat.bar_inertia = inertia;
  mat.dashpot_ratio = 0.0;
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("rebar");
  a.add(0.0, 0.0, r, div, a.support_index("anchor"));
  a.add(2.0 * r, 0.0, r, div, a.support_index("push"));
  model.materials = {mat};
  model.loads.gravity = 0.0;
  model.loads.supports = {{}, {solver::SupportMotion::Kind::constant_velocity, 0.0, 1e-3}};
  model.settings.dt = 1e-6;
  solver::Simulation sim(std::move(model));
  ASSERT_EQ(sim.bonds().size(), 1u);
  const auto& disc = sim.discs();
  const double kd = 12.0 * kE * inertia / std::pow(2.0 * r, 3), vy = area * kFy / std::sqrt(3.0);
  const double offset_at_yield = vy / kd;
  while (disc.kin[1].z < 0.5 * offset_at_yield) ASSERT_TRUE(sim.step());
  EXPECT_NEAR(-disc.fz[1] / (kd * disc.kin[1].z), 1.0, 1e-3);
  while (disc.kin[1].z < 2.0 * offset_at_yield) ASSERT_TRUE(sim.step());
  EXPECT_NEAR(-disc.fz[1] / vy, 1.0, 2e-3);
}

// A bar reversed after yield unloads at E_s and yields again in compression on the kinematic
// bound −f_y + E_h·(ε + ε_y) (Steel01's bilinear law). Values from that definition.
TEST(SteelBar, ReversesAtItsElasticModulusAndHardensKinematically) {
  solver::PairParams p{};
  p.bar_area = 1e-4;
  p.bar_modulus = kE;
  p.bar_yield = kFy;
  p.bar_hardening = (kFu - kFy) / (kEpsU - kEpsY);
  p.bar_rupture_strain = kEpsU;
  const double rest = 0.02, eh = p.bar_hardening;
  double plastic = 0.0;
  auto at = [&](double eps) {
    const solver::laws::BarResult r = solver::laws::bar_spring(p, rest * (1.0 + eps), rest, 0.0, 0.0, plastic, false);
    plastic = r.plastic;
    return r.normal / p.bar_area;
  };
  EXPECT_NEAR(at(0.5 * kEpsY), 0.5 * kFy, 1e-6 * kFy);
  const double top = at(0.02);
  EXPECT_NEAR(top, kFy + eh * (0.02 - kEpsY), 1e-6 * kFy);
  EXPECT_NEAR(at(0.02 - kEpsY), top - kFy, 1e-6 * kFy);  // elastic unloading at E_s
  const double eps_c = 0.02 - 3.0 * kEpsY;                // reversed beyond the compressive bound
  EXPECT_NEAR(at(eps_c), -kFy + eh * (eps_c + kEpsY), 1e-6 * kFy);
}

// A bar runs between two discs of its division and into the ground that anchors it, not across
// the joint with plain concrete (that bond is the concrete's alone).
TEST(SteelBar, PairTablePutsBarsOnlyAlongTheBar) {
  solver::Material concrete = fixtures::stiff_material(1e8, 5e7);
  solver::Material rebar = concrete;
  rebar.bar_area = 3e-4;
  const std::vector<solver::Joint> joints = {{0, 1, solver::JointKind::bonded}, {1, 2, solver::JointKind::bonded}};
  const solver::PairTable t = solver::make_pair_table({concrete, rebar, concrete}, joints, {false, false, true});
  EXPECT_EQ(t.at(1, 1).bar_area, 3e-4);
  EXPECT_EQ(t.at(0, 1).bar_area, 0.0);
  EXPECT_EQ(t.at(1, 2).bar_area, 3e-4);  // division 2 is a support (ground): the bar's anchorage
  EXPECT_EQ(t.at(0, 0).bar_area, 0.0);
}
