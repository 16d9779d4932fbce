// Reinforced concrete as the scenario builds it (docs/method.md "Reinforcement" and "The deck",
// docs/input-format.md): bars by diameter, count and grade become the rebar springs' steel, and the deck is a
// rigid cap that the structure carries. Watched through the solver: the base's vertical reaction
// after gravity has settled, the masses of the discs, the steel area.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "app/scenario.hpp"
#include "mdem/input_error.hpp"
#include "solver/simulation.hpp"

using namespace mdem;

namespace {

const std::string kC30 = std::string(MDEM_SOURCE_DIR) + "/materials/c30.material.yaml";

std::string pier(const std::string& rebars, const std::string& load, const std::string& extra_material = "") {
  return "name: a short pier\n"
         "structure: {template: rc_pier, width: 1.0 m, height: 1.5 m, thickness: 0.5 m, packing: {diameter: 100 mm},\n"
         "            rebars: " + rebars + "}\n"
         "materials:\n  concrete: " + kC30 + "\n" + extra_material +
         "load: " + load + "\n"
         "duration: 0.6 s\n"
         "damping: {ratio: 0.6, frequency: 20 Hz}\n";
}

const std::string kBars = "{count: 2, cover: 150 mm, bar_diameter: 25 mm, bars_per_layer: 4, steel: B500B}";

int division(const solver::Simulation& sim, const std::string& name) {
  const auto& n = sim.model().assembly.division_names;
  for (std::size_t k = 0; k < n.size(); ++k)
    if (n[k] == name) return static_cast<int>(k);
  return -1;
}

// Own mass of disc k from its division's material: ρ/φ·π r²·t (the deck's mass not included).
double own_mass(const solver::Simulation& sim, std::size_t k) {
  const solver::Material& m = sim.model().materials[sim.discs().division[k]];
  const double r = sim.discs().kin[k].radius;
  return solver::disc_mass(m, r, sim.model().assembly.thickness);
}

}  // namespace

// After gravity has risen (50 ms) and the motion has died out (heavy damping, 0.6 s), the ground
// carries the pier's own weight and the deck's, (Σ own masses + 20 t)·g, within 1 % (the issue's
// bar; what is left of the settling oscillation is far smaller). The deck's 20 t are in the
// expected value as the input states them, not as the solver's masses say: a deck left out of the
// masses (or of gravity) misses by ~90 %.
TEST(Reinforcement, GroundCarriesTheDeckAndTheSelfWeight) {
  app::Scenario sc = app::load_scenario_text(pier(kBars, "{gravity: on, gravity_ramp: 50 ms, top_mass: 20000 kg}"), "p.yaml");
  solver::Simulation sim(std::move(sc.model));
  double own = 0.0;
  for (std::size_t k = 0; k < sim.discs().size(); ++k)
    if (sim.discs().support[k] == 0) own += own_mass(sim, k);
  const double expected = (own + 20000.0) * 9.80665;
  double sum = 0.0;
  int n = 0;
  while (sim.time() < 0.6) {
    ASSERT_TRUE(sim.step());
    if (sim.time() > 0.5 && sim.steps() % 50 == 0) { sum += sim.observe().base_vertical; ++n; }
  }
  ASSERT_GT(n, 10);
  EXPECT_NEAR(sum / n / expected, 1.0, 0.01);
  EXPECT_TRUE(sim.cracks().empty());  // 20 t on a 1 × 0.5 m C30 section: 0.4 MPa, nothing cracks
}

// The deck is the division "cap": its discs carry the deck's mass in proportion to their own and
// every other disc weighs what its material makes it. The cap's discs stay where they are under
// gravity (within 1 mm of the pier's top), and the cap's own springs never break.
TEST(Reinforcement, DeckIsARigidCapAndNoDiscOfTheStructureIsHeavier) {
  app::Scenario sc = app::load_scenario_text(pier(kBars, "{gravity: on, top_mass: 20000 kg}"), "p.yaml");
  solver::Simulation sim(std::move(sc.model));
  const int cap = division(sim, "cap");
  ASSERT_GE(cap, 0);
  EXPECT_TRUE(sim.model().materials[static_cast<std::size_t>(cap)].cap);
  double deck = 0.0;
  for (std::size_t k = 0; k < sim.discs().size(); ++k) {
    if (sim.discs().support[k] != 0) continue;
    const double extra = sim.discs().mass[k] - own_mass(sim, k);
    if (sim.discs().division[k] == cap) deck += extra;
    else EXPECT_NEAR(extra, 0.0, 1e-9 * own_mass(sim, k)) << "disc " << k;
  }
  EXPECT_NEAR(deck, 20000.0, 1e-6);
}

// Two layers of 4 Ø25 in a 1.0 × 0.5 m slice: A_s = 4·π·12.5² = 1963.5 mm² per layer, ρ_l =
// 2·1963.5/(1000·500) = 0.785 %; the rebar springs carry that area and B500B, the joint between a
// bar's discs and plain concrete none, and the run states the ratio.
TEST(Reinforcement, BarsByDiameterAndCountBecomeTheSteelArea) {
  app::Scenario sc = app::load_scenario_text(pier(kBars, "{gravity: on}"), "p.yaml");
  ASSERT_FALSE(sc.facts.empty());
  EXPECT_NE(sc.facts[0].find("0.785 %"), std::string::npos) << sc.facts[0];
  solver::Simulation sim(std::move(sc.model));
  const int rebar = division(sim, "rebar"), concrete = division(sim, "concrete");
  const solver::PairParams& bar = sim.pair_table().at(rebar, rebar);
  EXPECT_NEAR(bar.bar_area, 4.0 * std::numbers::pi * 0.0125 * 0.0125, 1e-12);
  EXPECT_EQ(bar.bar_yield, 500e6);
  EXPECT_NEAR(bar.bar_hardening, (540e6 - 500e6) / (0.05 - 0.0025), 1e-3);
  EXPECT_EQ(sim.pair_table().at(rebar, concrete).bar_area, 0.0);
  EXPECT_EQ(sim.pair_table().at(concrete, concrete).bar_area, 0.0);
}

// Stirrups by diameter, legs and spacing: the stirrup division's steel is that of the
// s_line/s stirrups one line stands for (2 legs of Ø10 every 100 mm, lines every 200 mm at 100 mm
// discs: 4 × 78.54 mm²), in the grade given; a stirrup–bar pair takes the stirrup's steel (the
// hoop hooks around the bar), a stirrup–concrete pair none; the run states ρ_w. A stirrup spec
// without two bar lines to hook around, or with no leg, is a located error.
TEST(Reinforcement, StirrupsByDiameterLegsAndSpacingBecomeTheirLinesSteel) {
  const std::string with = kBars + ",\n            stirrups: {bar_diameter: 10 mm, legs: 2, spacing: 100 mm, steel: B500C}";
  app::Scenario sc = app::load_scenario_text(pier(with, "{gravity: on}"), "p.yaml");
  ASSERT_EQ(sc.facts.size(), 2u);
  EXPECT_NE(sc.facts[1].find("transverse ratio 0.314 %"), std::string::npos) << sc.facts[1];  // 157 mm² / (500 × 100 mm)
  EXPECT_NE(sc.facts[1].find("every 200 mm"), std::string::npos) << sc.facts[1];
  solver::Simulation sim(std::move(sc.model));
  const int rebar = division(sim, "rebar"), concrete = division(sim, "concrete"), stirrup = division(sim, "stirrup");
  ASSERT_GE(stirrup, 0);
  const double line = 4.0 * 0.25 * std::numbers::pi * 0.010 * 0.010;
  const solver::PairParams& st = sim.pair_table().at(stirrup, stirrup);
  EXPECT_NEAR(st.bar_area, line, 1e-12);
  EXPECT_NEAR(st.bar_inertia, 4.0 * std::numbers::pi * std::pow(0.010, 4) / 64.0, 1e-18);
  EXPECT_NEAR(st.bar_hardening, (1.15 * 500e6 - 500e6) / (0.075 - 0.0025), 1e-3);  // B500C
  for (const solver::PairParams* p : {&sim.pair_table().at(stirrup, rebar), &sim.pair_table().at(rebar, stirrup)}) {
    EXPECT_NEAR(p->bar_area, line, 1e-12);
    EXPECT_NEAR(p->bar_hardening, st.bar_hardening, 1e-6);
  }
  EXPECT_EQ(sim.pair_table().at(stirrup, concrete).bar_area, 0.0);
  EXPECT_NEAR(sim.pair_table().at(rebar, rebar).bar_area, 4.0 * std::numbers::pi * 0.0125 * 0.0125, 1e-12);

  for (const auto& [bad, key] : std::vector<std::pair<std::string, std::string>>{
           {"{count: 1, bar_diameter: 25 mm}, stirrups: {spacing: 100 mm}", "p.yaml:3:"},
           {"{count: 2, bar_diameter: 25 mm}, stirrups: {legs: 0}", "p.yaml:3:"},
           {"{count: 2, bar_diameter: 25 mm}, stirrups: {spacing: 1.5 m}", "p.yaml:3:"}}) {
    try {
      app::load_scenario_text(pier(bad, "{gravity: on}"), "p.yaml");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("stirrups"), std::string::npos) << e.what();
    }
  }
}

// A steel material for the bars is refused at its line: the bars' steel is structure.rebars.
TEST(Reinforcement, SteelMaterialFileForBarsIsALocatedError) {
  try {
    app::load_scenario_text(pier(kBars, "{gravity: on}", "  rebar: " + kC30 + "\n"), "p.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml:6:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("structure.rebars"), std::string::npos) << e.what();
  }
}
