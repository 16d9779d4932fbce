// The division-pair mixing rules (solver/pair_params.hpp), watched in the motion they produce:
// discs of two materials collide through element springs in series, 2·k_a·k_b/(k_a + k_b) (each
// disc brings half the gap), and a bonded joint carries the weaker material's pore-spring.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/pair_params.hpp"
#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

constexpr double kR = 0.005;
const double kPi = std::acos(-1.0);

solver::Material material(double kn) {
  solver::Material m = fixtures::stiff_material(kn, 0.0);
  m.kn_pore = kn;
  return m;
}

double disc_mass(const solver::Material& m) { return m.density * kPi * kR * kR * 0.1; }

// Two discs of divisions a and b (no joint: element springs only) approach at relative speed v
// and bounce: the contact lasts half a period of the contact spring, π·sqrt(m_red/k).
double contact_duration(const solver::Material& ma, const solver::Material& mb) {
  solver::Model model = fixtures::two_discs(kR, 2.0 * kR + 1e-5, ma, mb, false);
  model.settings.dt_factor = 0.05;  // ωΔt ≈ 0.035: the crossings interpolated to 1e-4 of the duration
  solver::Simulation sim(std::move(model));
  EXPECT_EQ(sim.bonds().size(), 0u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = 0.05;
  d.kin[1].vx = -0.05;
  auto overlap = [&] { return 2.0 * kR - (d.kin[1].x - d.kin[0].x); };
  double start = -1.0, prev = overlap();
  while (sim.steps() < 1'000'000) {
    EXPECT_TRUE(sim.step());
    const double now = overlap();
    if (prev <= 0.0 && now > 0.0) start = sim.time() - sim.dt() * now / (now - prev);
    if (start >= 0.0 && prev > 0.0 && now <= 0.0) return sim.time() - sim.dt() * now / (now - prev) - start;
    prev = now;
  }
  return -1.0;
}

// Two discs of divisions a and b bonded by a joint, a 10% gap between them: axial period of the
// pore-spring alone, 2π·sqrt(m_red/k).
double bonded_period(const solver::Material& ma, const solver::Material& mb) {
  solver::Material a = ma, b = mb;
  a.alpha = b.alpha = 1.2;
  solver::Model model = fixtures::two_discs(kR, 2.2 * kR, a, b, false, solver::JointKind::bonded);
  model.settings.dt_factor = 0.1;
  solver::Simulation sim(std::move(model));
  EXPECT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = -0.001;
  d.kin[1].vx = 0.001;
  std::vector<double> up;
  double prev = 0.0;
  while (up.size() < 11 && sim.steps() < 1'000'000) {
    EXPECT_TRUE(sim.step());
    const double now = d.kin[1].x - d.kin[0].x - 2.2 * kR;
    if (prev < 0.0 && now >= 0.0) up.push_back(sim.time() - sim.dt() * now / (now - prev));
    prev = now;
  }
  return up.size() == 11 ? (up.back() - up.front()) / 10.0 : -1.0;
}

}  // namespace

// Leapfrog's period error is (ωΔt)²/24 < 1e-4 at these steps; 0.5% leaves room for the
// interpolation and is far below what another rule gives (the mean of 1e7 and 4e7 is 25%
// stiffer than their series value, the stiffer one 2.5×).
TEST(PairParams, DiscsOfTwoMaterialsCollideThroughSpringsInSeries) {
  const solver::Material soft = material(1e7), hard = material(4e7);
  const double k = 2.0 * 1e7 * 4e7 / (1e7 + 4e7);
  const double mred = 0.5 * disc_mass(soft);
  EXPECT_NEAR(contact_duration(soft, hard) / (kPi * std::sqrt(mred / k)), 1.0, 5e-3);
  EXPECT_NEAR(contact_duration(soft, soft) / (kPi * std::sqrt(mred / 1e7)), 1.0, 5e-3);
}

TEST(PairParams, BondedJointCarriesTheWeakerPoreSpring) {
  const solver::Material soft = material(1e7), hard = material(4e7);
  const double mred = 0.5 * disc_mass(soft);
  EXPECT_NEAR(bonded_period(hard, soft) / (2.0 * kPi * std::sqrt(mred / 1e7)), 1.0, 5e-3);
}

// The rest of the table, row by row: the weaker strength and friction of the two, the larger
// dashpot ratio, pore-springs only within a division or across a bonded joint, and a support
// division (ground, platens) paired with the material of the member it holds.
TEST(PairParams, TableTakesTheWeakerStrengthAndTheSupportTakesTheMember) {
  solver::Material a = material(1e7), b = material(4e7), support = material(9e9);
  a.beta = 1.001; b.beta = 1.002;
  a.cohesion = 30.0; b.cohesion = 20.0;
  a.pore_friction = 0.4; b.pore_friction = 0.6;
  a.contact_friction = 0.7; b.contact_friction = 0.3;
  a.dashpot_ratio = 0.1; b.dashpot_ratio = 0.05;
  const solver::PairTable none = solver::make_pair_table({a, b, support}, {}, {false, false, true});
  const solver::PairTable joint = solver::make_pair_table({a, b, support}, {{0, 1, solver::JointKind::bonded}}, {false, false, true});
  const solver::PairParams& ab = joint.at(0, 1);
  EXPECT_EQ(ab.beta, 1.001);
  EXPECT_EQ(ab.cohesion, 20.0);
  EXPECT_EQ(ab.pore_friction, 0.4);
  EXPECT_EQ(ab.contact_friction, 0.3);
  EXPECT_EQ(ab.dashpot_ratio, 0.1);
  EXPECT_TRUE(ab.bonded);
  EXPECT_FALSE(none.at(0, 1).bonded);
  EXPECT_TRUE(none.at(0, 0).bonded);
  EXPECT_EQ(joint.at(1, 0).kn_contact, ab.kn_contact);  // symmetric
  // The support holding a: a's own springs, not the support material's or a series with it.
  EXPECT_EQ(none.at(2, 0).kn_contact, a.kn_contact);
  EXPECT_EQ(none.at(0, 2).kn_pore, a.kn_pore);
}
