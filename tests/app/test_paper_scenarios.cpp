// Every bundled scenario runs, and the paper's cases crack first where the paper says
// (§4: Fig. 4 compression, Fig. 5 frame, Fig. 10 short rebars). Runs are shortened.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "app/scenario.hpp"
#include "solver/simulation.hpp"

using namespace mdem;

namespace {

const std::string kScenarios = std::string(MDEM_SOURCE_DIR) + "/scenarios";

struct Ran {
  std::unique_ptr<solver::Simulation> sim;
  std::vector<std::array<double, 2>> initial;  // every disc's position at t = 0
  bool stable = true;
};

// Runs a bundled scenario to `duration` (or until `stop` says enough).
template <typename Stop>
Ran run_scenario(const std::string& file, double duration, Stop stop) {
  app::Scenario sc = app::load_scenario(kScenarios + "/" + file);
  sc.model.settings.duration = duration;
  sc.model.settings.threads = 1;  // ctest runs tests side by side: one thread each
  Ran r;
  r.sim = std::make_unique<solver::Simulation>(std::move(sc.model));
  r.initial = r.sim->initial_positions();
  while (r.sim->time() < duration && !stop(*r.sim))
    if (!(r.stable = r.sim->step())) break;
  return r;
}

Ran run_scenario(const std::string& file, double duration) {
  return run_scenario(file, duration, [](const solver::Simulation&) { return false; });
}

int division_of(const solver::Simulation& s, const std::string& name) {
  const auto& names = s.model().assembly.division_names;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}

}  // namespace

TEST(PaperScenarios, EveryBundledScenarioRunsShortened) {
  int count = 0;
  for (const auto& dir : {kScenarios, kScenarios + "/paper"})
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      ++count;
      app::Scenario sc = app::load_scenario(entry.path().string());
      sc.model.settings.threads = 1;  // ctest runs tests side by side: one thread each
      solver::Simulation sim(std::move(sc.model));
      for (int k = 0; k < 300; ++k) ASSERT_TRUE(sim.step()) << entry.path() << ": " << sim.instability();
      EXPECT_GT(sim.bonds().size(), sim.discs().size()) << entry.path();
    }
  EXPECT_EQ(count, 8);  // seven cases of the paper and the El Centro demo
}

// Fig. 4: "small cracks occur parallel to the loading direction because the pore-springs in
// the horizontal direction disappear ... most are produced by tension".
TEST(PaperScenarios, Fig4CompressionCracksParallelToLoadMostlyByTension) {
  Ran r = run_scenario("paper/fig4-specimen-compression.yaml", 6e-3);
  ASSERT_TRUE(r.stable) << r.sim->instability();
  const auto& s = *r.sim;
  ASSERT_GT(s.cracks().size(), 50u);
  int horizontal = 0, tension = 0;
  for (const auto& c : s.cracks()) {
    const auto& a = r.initial[static_cast<std::size_t>(c.i)];
    const auto& b = r.initial[static_cast<std::size_t>(c.j)];
    const double dx = std::abs(b[0] - a[0]), dz = std::abs(b[1] - a[1]);
    horizontal += dx > dz;
    tension += c.cause == static_cast<uint8_t>(solver::BondState::cracked_tension);
  }
  const double n = static_cast<double>(s.cracks().size());
  // A random packing has as many bonds nearer horizontal as nearer vertical; "most" = over half.
  EXPECT_GT(horizontal / n, 0.5) << horizontal << " of " << n;
  EXPECT_GT(tension / n, 0.5) << tension << " of " << n;
}

// Fig. 5: "In stage 2, shear cracks appear at the foot of the frame ... In stage 3 concentrated
// stress acts on the beam-column connections": the column feet crack before the joints.
TEST(PaperScenarios, Fig5FrameCracksAtColumnFeetBeforeBeamJoints) {
  double first_foot = -1.0, first_joint = -1.0;
  std::size_t seen = 0;
  const double joint_z = 3.0 - 0.3 - 0.3;  // within a beam depth below the beam's soffit
  Ran r = run_scenario("paper/fig5-frame-impulse.yaml", 0.15, [&](const solver::Simulation& s) {
    const auto& c = s.cracks();
    for (; seen < c.size(); ++seen) {
      if (c[seen].z < 0.2 + 0.3 && first_foot < 0) first_foot = c[seen].time;
      if (c[seen].z > joint_z && first_joint < 0) first_joint = c[seen].time;
    }
    return first_foot >= 0 && first_joint >= 0;
  });
  ASSERT_TRUE(r.stable) << r.sim->instability();
  ASSERT_GE(first_foot, 0.0) << "no crack at the column feet";
  ASSERT_GE(first_joint, 0.0) << "no crack at the beam joints";
  EXPECT_LT(first_foot, first_joint);
}

// Fig. 10: "an additional horizontal crack is present approximately at the top of the
// reinforcing bars": the band at the cut-off height holds more broken springs than the
// bands just above and below it.
TEST(PaperScenarios, Fig10CracksConcentrateAtRebarCutOff) {
  Ran r = run_scenario("paper/fig10-rc-short-rebars-sine.yaml", 0.45);
  ASSERT_TRUE(r.stable) << r.sim->instability();
  const auto& s = *r.sim;
  const double cut = 1.5, band = 0.25;  // half of the 3 m pier; bands of five disc rows
  int at = 0, above = 0, below = 0;
  for (const auto& c : s.cracks()) {
    if (std::abs(c.z - cut) < band / 2) ++at;
    else if (c.z >= cut + band / 2 && c.z < cut + 1.5 * band) ++above;
    else if (c.z <= cut - band / 2 && c.z > cut - 1.5 * band) ++below;
  }
  EXPECT_GT(at, above);
  EXPECT_GT(at, below);
  EXPECT_GT(at, 0);
  EXPECT_GE(division_of(s, "rebar"), 0);
}
