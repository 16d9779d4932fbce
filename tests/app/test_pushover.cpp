// The pushover (docs/method.md "Loads", docs/validation.md): the shortened section-analysis check
// of issue 14, and what the actuator does. The pier of scenarios/validation/pier-pushover.yaml
// (ρ_l 0.5 %, N = 0.05·f_c·b·h, 100 mm discs) pushed to 1 % drift: its peak lateral force against
// M_n/H from plane-section analysis (validation/section_analysis.hpp, EC2 parabola–rectangle and
// B500B, with the axial force the base carries), and the cap following the actuator's target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "app/scenario.hpp"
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

// Measured at 313.0 kN against M_n/H = 919 kN·m / 2.832 m = 324.6 kN (−3.6 %; docs/validation.md has
// all four cases). The bar is 15 %. A bar that stayed elastic past f_y, or a deck left
// out of the axial force, moves the peak far outside it; so would the rim-arm torque that held a
// cracked pier up at 4.5× its strength (laws/relative_motion.hpp).
TEST(Pushover, PeakForceOfThePierMatchesSectionAnalysis) {
  app::Scenario sc = app::load_scenario_text(shortened(1.0), kScenario);
  sc.model.settings.threads = 1;
  solver::Simulation sim(std::move(sc.model));
  const auto& names = sim.model().assembly.division_names;
  const auto cap = static_cast<uint16_t>(std::find(names.begin(), names.end(), "cap") - names.begin());
  double height = 0.0, mass = 0.0;
  for (std::size_t k = 0; k < sim.discs().size(); ++k)
    if (sim.discs().division[k] == cap) { height += sim.discs().mass[k] * sim.discs().kin[k].z; mass += sim.discs().mass[k]; }
  height /= mass;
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
