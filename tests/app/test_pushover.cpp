// The pushover (docs/method.md "Loads", docs/validation.md): the shortened section-analysis check
// of issue 14, and what the actuator does. The pier of scenarios/validation/pier-pushover.yaml
// (ρ_l 0.5 %, N = 0.05·f_c·b·h, 100 mm discs) pushed to 1 % drift: its peak lateral force against
// M_n/H from plane-section analysis (validation/section_analysis.hpp, EC2 parabola–rectangle and
// B500B, with the axial force the base carries), and the cap following the actuator's target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "app/scenario.hpp"
#include "mdem/input_error.hpp"
#include "solver/simulation.hpp"
#include "validation/section_analysis.hpp"

using namespace mdem;

namespace {

const std::string kScenario = std::string(MDEM_SOURCE_DIR) + "/scenarios/validation/pier-pushover.yaml";

std::string shortened(double drift_pct) {
  std::ifstream in(kScenario);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string from = "drift: 3 %", dur = "duration: 4.8 s";
  text.replace(text.find(from), from.size(), "drift: " + std::to_string(drift_pct) + " %");
  text.replace(text.find(dur), dur.size(), "duration: " + std::to_string(0.3 + drift_pct * 0.01 * 2.9 / 0.02) + " s");
  return text;
}

}  // namespace

// Measured at 316.9 kN against M_n/H = 919 kN·m / 2.832 m = 324.6 kN (−2.4 %, with the scenario's
// stirrups; 313.0 kN before them; docs/validation.md has all four cases). The bar is 15 %. A bar that stayed elastic past f_y, or a deck left
// out of the axial force, moves the peak far outside it; so would the rim-arm torque that held a
// cracked pier up at 4.5× its strength (laws/relative_motion.hpp).
TEST(Pushover, PeakForceOfThePierMatchesSectionAnalysis) {
  app::Scenario sc = app::load_scenario_text(shortened(1.0), kScenario);
  sc.model.settings.threads = 1;
  solver::Simulation sim(std::move(sc.model));
  const double height = sim.actuator_height();  // the cap's centre of mass, where the actuator acts
  double base_n = 0.0, peak = 0.0, worst_lag = 0.0;
  const auto every = static_cast<int64_t>(2e-3 / sim.dt());
  while (sim.time() < sim.model().settings.duration) {
    ASSERT_TRUE(sim.step()) << sim.instability();
    if (sim.steps() % every != 0) continue;
    const solver::Observables o = sim.observe();
    if (sim.time() < 0.29) base_n = o.base_vertical;
    if (sim.time() < 0.3) continue;
    ASSERT_LT(o.kinetic_energy, 1000.0) << "not quasi-static at t = " << sim.time();
    peak = std::max(peak, o.actuator_force);
    const double target = 0.02 * (sim.time() - 0.3);
    worst_lag = std::max(worst_lag, std::abs(o.actuator_displacement - target));
  }
  // The axial force at the base: 680 kN from the actuator plus the deck (5 t) and the pier, 761 kN
  // = 0.05·f_c·b·h within 1 % (the bar for the reaction).
  EXPECT_NEAR(base_n / (0.05 * 30.43e6 * 0.5 * 1.0), 1.0, 0.01);
  validation::RectSection section{1.0, 0.5, {{0.075, 1.25e-3}, {0.925, 1.25e-3}}};
  validation::Concrete concrete;
  concrete.fc = 30.43e6;
  const validation::SectionPoint mn = validation::nominal_strength(section, concrete, validation::SteelGrade{}, base_n);
  std::printf("peak %.1f kN to 1%% drift, M_n/H %.1f kN, N %.1f kN\n", peak / 1e3, mn.moment / height / 1e3, base_n / 1e3);
  EXPECT_NEAR(peak / (mn.moment / height), 1.0, 0.15) << "peak " << peak << " N, M_n/H " << mn.moment / height << " N";
  // The actuator (K = M(2π·50 Hz)²) keeps the cap within a millimetre of its target while the pier
  // resists ~300 kN: F/K ≈ 0.3 MN / 0.5 GN/m = 0.6 mm.
  EXPECT_LT(worst_lag, 1.5e-3);
}

namespace {

struct PushResult {
  double peak = 0.0, peak_drift = 0.0, base_n = 0.0, height = 0.0;
};

// The pier with `bars` in place of the scenario's rebars (and without its stirrups when
// `stirrups` is false), pushed to `drift_pct`; the peak lateral force while the kinetic energy
// stays below 1 kJ (quasi-static, as in bench/pushover_validation.cpp).
PushResult push(double drift_pct, const std::string& bars, double axial_kn, bool stirrups) {
  std::string text = shortened(drift_pct);
  const std::string from = "bar_diameter: 20 mm, bars_per_layer: 3.979", load = "axial_load: 677 kN";
  text.replace(text.find(from), from.size(), bars);
  text.replace(text.find(load), load.size(), "axial_load: " + std::to_string(axial_kn) + " kN");
  if (!stirrups) {
    const auto at = text.find("  stirrups:");
    text.erase(at, text.find('\n', at) + 1 - at);
  }
  app::Scenario sc = app::load_scenario_text(text, kScenario);
  sc.model.settings.threads = 1;
  solver::Simulation sim(std::move(sc.model));
  PushResult r;
  r.height = sim.actuator_height();
  const auto every = static_cast<int64_t>(2e-3 / sim.dt());
  while (sim.time() < sim.model().settings.duration && sim.step()) {
    if (sim.steps() % every != 0) continue;
    const solver::Observables o = sim.observe();
    if (sim.time() < 0.29) r.base_n = o.base_vertical;
    if (sim.time() < 0.3) continue;
    if (o.kinetic_energy > 1000.0) break;
    if (o.actuator_force > r.peak) {
      r.peak = o.actuator_force;
      r.peak_drift = o.actuator_displacement / r.height;
    }
  }
  return r;
}

}  // namespace

// Stirrups make a heavily reinforced pier (ρ_l 2 %, N = 0.05·f_c·b·h, the third section-analysis
// case) fail in flexure: with the scenario's 2 legs of Ø14 every 100 mm (built as a line every
// 200 mm) it reaches M_n/H = 897 kN within 15 % by 1 % drift (measured 0.97 by 0.8 % drift, 1.035
// at its peak at 2.4 %: docs/validation.md). Without them a diagonal crack from the tension bar
// to the compression toe opens at 0.12 % drift and the force falls from ~300 kN (measured 0.33 of
// M_n/H): the shear strength of a member without shear reinforcement, well below its flexural
// strength, as EC2 6.2.2's V_Rd,c (≈ 0.5 MN here with mean strengths) says it must be.
TEST(Pushover, StirrupsLetAHeavilyReinforcedPierReachItsFlexuralStrength) {
  const std::string bars = "bar_diameter: 25 mm, bars_per_layer: 10.19";  // 5002 mm² per layer
  const double axial = 0.05 * 30.43e6 * 0.5 * 1.0 / 1e3 - 81.0;           // less the deck and the pier above the base
  const PushResult with = push(1.0, bars, axial, true), without = push(0.5, bars, axial, false);
  validation::RectSection section{1.0, 0.5, {{0.075, 5.002e-3}, {0.925, 5.002e-3}}};
  validation::Concrete concrete;
  concrete.fc = 30.43e6;
  const double vn = validation::nominal_strength(section, concrete, validation::SteelGrade{}, with.base_n).moment / with.height;
  std::printf("rho 2%%: M_n/H %.1f kN; with stirrups %.1f kN at %.2f %% drift; without %.1f kN at %.2f %%\n", vn / 1e3,
              with.peak / 1e3, 100 * with.peak_drift, without.peak / 1e3, 100 * without.peak_drift);
  EXPECT_NEAR(with.peak / vn, 1.0, 0.15);
  EXPECT_LT(without.peak / vn, 0.5);
}

// A cyclic history (FEMA 461's shape): each amplitude `repeat` times, +a then −a, triangular at the
// given speed, back to 0 at the end; the drift is over the height of the cap's centre of mass, the
// height the solver reports (/meta actuator_height). And `drift` with `cycles` is a located error.
TEST(Pushover, CyclicHistoryIsTriangularAtConstantSpeed) {
  std::string text = shortened(1.0);
  const std::string from = "drift: 1.000000 %";
  text.replace(text.find(from), from.size(), "cycles: [0.1 %, 0.3 %], repeat: 2");
  const std::string speed = "speed: 20 mm/s";
  text.replace(text.find(speed), speed.size(), "speed: 40 mm/s");
  app::Scenario sc = app::load_scenario_text(text, kScenario);
  const std::vector<double> t = sc.model.loads.actuator.time, u = sc.model.loads.actuator.target;
  solver::Simulation sim(std::move(sc.model));
  const double h = sim.actuator_height();
  ASSERT_GT(h, 2.5);
  const std::vector<double> expected = {0.0, 0.0, 0.001, -0.001, 0.001, -0.001, 0.003, -0.003, 0.003, -0.003, 0.0};
  ASSERT_EQ(u.size(), expected.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    EXPECT_NEAR(u[k], expected[k] * h, 1e-12) << k;
    if (k >= 2) {
      EXPECT_NEAR(t[k] - t[k - 1], std::abs(u[k] - u[k - 1]) / 0.04, 1e-12) << k;
    }
  }
  EXPECT_DOUBLE_EQ(t[1], 0.3);

  std::string both = shortened(1.0);
  const auto at = both.find("drift: 1.000000 %");
  both.insert(at, "cycles: [0.1 %], ");
  try {
    app::load_scenario_text(both, kScenario);
    FAIL() << "accepted drift and cycles together";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pier-pushover.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("load.pushover"), std::string::npos) << e.what();
  }
}

// The published column test (scenarios/validation/tanaka-park-1990-unit5.yaml, run by
// bench/published_column.cpp, docs/validation.md) loads, and its drift is over the test's shear
// span: the cap's centre of mass within 1% of L = 1.65 m (measured 1.653 m at 50 mm discs; a
// changed height or cap depth that moved it would compare drifts over different lengths).
TEST(Pushover, PublishedColumnScenarioLoadsWithTheTestsShearSpan) {
  const std::string file = std::string(MDEM_SOURCE_DIR) + "/scenarios/validation/tanaka-park-1990-unit5.yaml";
  app::Scenario sc = app::load_scenario(file);
  EXPECT_DOUBLE_EQ(sc.model.loads.actuator.axial_force, 963e3);
  solver::Simulation sim(std::move(sc.model));
  EXPECT_NEAR(sim.actuator_height() / 1.65, 1.0, 0.01);
}
