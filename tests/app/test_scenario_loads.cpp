// Scenario keys that change the physics reach the solver: a material's stiffness_scale, the
// gravity ramp and a superimposed top mass, read through the scenario into the Simulation.
// (The solver's own tests check what the solver does with them: tests/solver/test_loads.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "app/scenario.hpp"
#include "solver/simulation.hpp"

using namespace mdem;

namespace {

std::string block(const std::string& concrete, const std::string& load) {
  return "name: keys reach the solver\n"
         "structure: {template: block, nx: 8, nz: 8, diameter: 10 mm, thickness: 0.1 m, support: platens}\n"
         "materials:\n  concrete: " + concrete + "\n"
         "load: " + load + "\n"
         "duration: 1 ms\n";
}

const std::string kC30 = std::string(MDEM_SOURCE_DIR) + "/materials/c30-triangular.material.yaml";  // the block is a lattice

double free_mass(const solver::Simulation& sim) {
  double m = 0.0;
  for (std::size_t k = 0; k < sim.discs().size(); ++k)
    if (sim.discs().support[k] == 0) m += sim.discs().mass[k];
  return m;
}

}  // namespace

// Every spring 4× stiffer: the springs the solver uses are 4× the material's, and the stable
// step, ∝ sqrt(m/k) whichever limit governs, is halved.
TEST(ScenarioLoads, StiffnessScaleReachesTheSprings) {
  const std::string load = "{gravity: off, platen: {velocity: 0.1 m/s}}";
  app::Scenario plain = app::load_scenario_text(block(kC30, load), "s.yaml");
  app::Scenario scaled = app::load_scenario_text(block("{file: " + kC30 + ", stiffness_scale: 4}", load), "s.yaml");
  solver::Simulation a(std::move(plain.model)), b(std::move(scaled.model));
  const solver::PairParams &pa = a.pair_table().at(0, 0), &pb = b.pair_table().at(0, 0);
  EXPECT_DOUBLE_EQ(pb.kn_pore / pa.kn_pore, 4.0);
  EXPECT_DOUBLE_EQ(pb.ks_pore / pa.ks_pore, 4.0);
  EXPECT_DOUBLE_EQ(pb.kn_contact / pa.kn_contact, 4.0);
  EXPECT_DOUBLE_EQ(pb.ks_contact / pa.ks_contact, 4.0);
  EXPECT_NEAR(b.dt() / a.dt(), 0.5, 1e-12);
  EXPECT_EQ(pb.cohesion, pa.cohesion);  // strengths are not scaled
}

TEST(ScenarioLoads, GravityRampAndTopMassReachTheSolver) {
  app::Scenario without = app::load_scenario_text(block(kC30, "{gravity: on, platen: {velocity: 0.1 m/s}}"), "s.yaml");
  app::Scenario with = app::load_scenario_text(
      block(kC30, "{gravity: on, gravity_ramp: 20 ms, top_mass: 3 kg, platen: {velocity: 0.1 m/s}}"), "s.yaml");
  solver::Simulation a(std::move(without.model)), b(std::move(with.model));
  EXPECT_NEAR(free_mass(b) - free_mass(a), 3.0, 1e-12);  // the whole top mass, on free discs
  EXPECT_EQ(b.model().loads.gravity_ramp, 0.02);
  EXPECT_EQ(a.model().loads.gravity_ramp, 0.0);
  EXPECT_EQ(b.model().loads.gravity, 9.80665);
}
