// Golden regressions: two short bundled scenarios, a few key numbers each, compared with the
// values in tests/data/golden/*.golden within the tolerance stated there for each number.
// The same build gives bit-identical numbers for any thread count; the tolerances leave room for
// another compiler's round-off, which a cracking run amplifies (see the files).
//
// When the physics changes on purpose, regenerate them and say why in the commit:
//   MDEM_UPDATE_GOLDEN=1 build/tests/mdem_tests_app --gtest_filter='Golden.*'
// (the values are rewritten, the tolerances and comments kept; review the diff).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/scenario.hpp"
#include "solver/simulation.hpp"

using namespace mdem;

namespace {

const std::string kSource = MDEM_SOURCE_DIR;

// The numbers a scenario is judged by, in the order written.
std::vector<std::pair<std::string, double>> key_numbers(const std::string& scenario, double duration) {
  app::Scenario sc = app::load_scenario(kSource + "/scenarios/" + scenario);
  sc.model.settings.duration = duration;
  sc.model.settings.threads = 1;
  solver::Simulation sim(std::move(sc.model));
  double base_shear = 0.0, platen = 0.0, kinetic = 0.0, drift = 0.0;
  while (sim.time() < duration) {
    EXPECT_TRUE(sim.step()) << sim.instability();
    if (sim.steps() % 20 != 0) continue;
    const solver::Observables o = sim.observe();
    base_shear = std::max(base_shear, std::abs(o.base_shear));
    platen = std::max(platen, std::abs(o.platen_force));
    kinetic = std::max(kinetic, o.kinetic_energy);
    drift = std::max(drift, std::abs(o.top_displacement));
  }
  const solver::Observables o = sim.observe();
  return {{"steps", static_cast<double>(sim.steps())},
          {"cracks_tension", static_cast<double>(o.cracks_tension)},
          {"cracks_shear", static_cast<double>(o.cracks_shear)},
          {"peak_base_shear_N", base_shear},
          {"peak_platen_force_N", platen},
          {"peak_kinetic_energy_J", kinetic},
          {"peak_top_displacement_m", drift},
          {"final_strain_energy_J", o.strain_energy}};
}

struct Golden {
  std::vector<std::string> lines;                // the file as it is, comments included
  std::map<std::string, std::pair<double, double>> values;  // key → (value, tolerance)
};

Golden read_golden(const std::string& path) {
  Golden g;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    g.lines.push_back(line);
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    double value = 0.0, tolerance = 0.0;
    if (s >> key >> value >> tolerance) g.values[key] = {value, tolerance};
  }
  return g;
}

// Each line `key value tolerance  # why`: |measured − value| ≤ tolerance·max(|value|, 1).
void check(const std::string& name, const std::string& scenario, double duration) {
  const std::string path = kSource + "/tests/data/golden/" + name + ".golden";
  const auto measured = key_numbers(scenario, duration);
  Golden g = read_golden(path);
  if (std::getenv("MDEM_UPDATE_GOLDEN") != nullptr) {
    std::ofstream out(path);
    for (const std::string& line : g.lines) {
      std::istringstream s(line);
      std::string key;
      s >> key;
      auto it = std::find_if(measured.begin(), measured.end(), [&](const auto& m) { return m.first == key; });
      if (line.empty() || line[0] == '#' || it == measured.end()) { out << line << "\n"; continue; }
      const auto why = line.find('#');
      std::ostringstream v;
      v.precision(10);
      v << key << " " << it->second << " " << g.values[key].second;
      out << v.str() << (why == std::string::npos ? "" : "  " + line.substr(why)) << "\n";
    }
    GTEST_SKIP() << "rewrote " << path;
  }
  ASSERT_FALSE(g.values.empty()) << path << " is missing or empty";
  for (const auto& [key, value] : measured) {
    const auto it = g.values.find(key);
    ASSERT_NE(it, g.values.end()) << path << " has no line for " << key;
    const auto [expected, tolerance] = it->second;
    EXPECT_LE(std::abs(value - expected), tolerance * std::max(std::abs(expected), 1.0))
        << name << ": " << key << " = " << value << ", golden " << expected << " ± " << tolerance * 100 << "%";
  }
}

}  // namespace

TEST(Golden, Fig4SpecimenCompressionFirstCracks) { check("fig4-compression", "paper/fig4-specimen-compression.yaml", 0.02); }

TEST(Golden, Fig10ShortRebarPierUnderSine) { check("fig10-short-rebars", "paper/fig10-rc-short-rebars-sine.yaml", 0.05); }
