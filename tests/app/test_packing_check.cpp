// A member is built from the packing its material was calibrated on (docs/input-format.md,
// "Packing"): without `packing.kind` the material's own grading, scaled to `diameter`; a
// material on another packing is an input error unless `mdem run --allow-uncalibrated`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "app/material_file.hpp"
#include "app/scenario.hpp"
#include "mdem/input_error.hpp"
#include "reports/run_file.hpp"
#include "scratch_dir.hpp"

using namespace mdem;

namespace {

const std::string kMaterials = std::string(MDEM_SOURCE_DIR) + "/materials/";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A 40 × 40 lattice block between platens (triangular, 10 mm) of `material`.
std::string block_of(const std::string& material) {
  return "name: packing check\n"
         "structure: {template: block, nx: 12, nz: 12, diameter: 10 mm, thickness: 0.1 m, support: platens}\n"
         "materials:\n"
         "  concrete: " + material + "\n"  // line 4, column 13
         "load: {gravity: off, platen: {velocity: 0.1 m/s}}\n"
         "duration: 1 ms\n";
}

std::string error_of(const std::string& text, const app::ScenarioOptions& o = {}) {
  try {
    app::load_scenario_text(text, "s.yaml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

int run_cli(const test::ScratchDir& dir, const std::string& args, std::string* err) {
  const std::string cmd = std::string(MDEM_BINARY) + " " + args + " > " + (dir / "out.txt").string() + " 2> " +
                          (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  *err = read_text(dir / "err.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

// The bundled C30 was calibrated on a random 5–10 mm packing; a lattice block of it is refused
// at the material's own line and column, naming both packings and the fixes.
TEST(PackingCheck, MaterialOnAnotherPackingIsALocatedInputError) {
  const std::string msg = error_of(block_of(kMaterials + "c30.material.yaml"));
  EXPECT_EQ(msg.rfind("s.yaml:4:13: materials.concrete: expected a material calibrated on a triangular packing", 0), 0u)
      << msg;
  EXPECT_NE(msg.find("calibrated on a random packing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("gravel: {packing: triangular, diameter: 10 mm}"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--allow-uncalibrated"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;

  // The other way round: a lattice-calibrated material in a random member.
  const std::string wall = "structure: {template: wall, width: 0.6 m, height: 0.4 m, thickness: 0.2 m,\n"
                           "  packing: {kind: random, min_diameter: 40 mm, max_diameter: 80 mm}}\n"
                           "materials: {wall: " + kMaterials + "c30-triangular.material.yaml}\n"
                           "load: {gravity: on}\nduration: 1 ms\n";
  const std::string back = error_of(wall);
  EXPECT_NE(back.find("materials.wall: expected a material calibrated on a random packing"), std::string::npos) << back;
  EXPECT_NE(back.find("got " + kMaterials + "c30-triangular.material.yaml, calibrated on a triangular packing"),
            std::string::npos) << back;
  EXPECT_NE(back.find("gravel: {min_diameter: 40 mm, max_diameter: 80 mm}"), std::string::npos) << back;

  // Calibrated on this packing, or inline ("any"): accepted.
  EXPECT_EQ(error_of(block_of(kMaterials + "c30-triangular.material.yaml")), "");
  app::ScenarioOptions allow;
  allow.allow_uncalibrated = true;
  EXPECT_EQ(error_of(block_of(kMaterials + "c30.material.yaml"), allow), "");
}

// The command line: exit 2 and the one located line; with --allow-uncalibrated the run goes on
// and run.h5 keeps the warning.
TEST(PackingCheck, CliRefusesUnlessAllowedAndTheRunFileKeepsTheWarning) {
  test::ScratchDir dir;
  const std::string scenario = (dir / "s.yaml").string();
  std::ofstream(scenario) << block_of(kMaterials + "c30.material.yaml");
  const std::string run = (dir / "run.h5").string();
  std::string err;
  EXPECT_EQ(run_cli(dir, "run " + scenario + " -q -o " + run, &err), 2) << err;
  EXPECT_TRUE(std::regex_search(err, std::regex("^.*s\\.yaml:4:13: materials\\.concrete: expected a material "
                                                "calibrated on a triangular packing .* random packing")))
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(std::filesystem::exists(run)) << "nothing written for bad input";

  ASSERT_EQ(run_cli(dir, "run " + scenario + " -q --allow-uncalibrated --duration 0.0001 -o " + run, &err), 0) << err;
  EXPECT_NE(err.find("warning: materials.concrete: calibrated on a random packing, used on a triangular one"),
            std::string::npos)
      << err;
  const reports::RunFile file(run);
  bool kept = false;
  for (const std::string& w : file.meta().warnings)
    kept = kept || w.rfind("materials.concrete: calibrated on a random packing, used on a triangular one", 0) == 0;
  EXPECT_TRUE(kept) << "in /meta/warnings";
}

// `packing: {diameter: D}`: the grading the material was calibrated on, scaled by D / (its mean):
// C30, 5.0012–9.9984 mm around 7.4639 mm, at D = 100 mm gives uniform sizes from 67.0 to 134.0 mm,
// and its cohesion scales by exactly D / 7.4639 mm (and the thickness ratio).
TEST(PackingCheck, DefaultPackingIsTheMaterialsGradingScaledToTheDiameter) {
  const app::MaterialFile c30 = app::load_material_file(kMaterials + "c30.material.yaml");
  const std::string text = "structure: {template: wall, width: 2.0 m, height: 1.5 m, thickness: 0.2 m,\n"
                           "  packing: {diameter: 100 mm}}\n"
                           "materials: {wall: " + kMaterials + "c30.material.yaml}\n"
                           "load: {gravity: on}\nduration: 1 ms\n";
  const app::Scenario sc = app::load_scenario_text(text, "s.yaml");
  const solver::Assembly& a = sc.model.assembly;
  const int wall = static_cast<int>(std::find(a.division_names.begin(), a.division_names.end(), "wall") -
                                    a.division_names.begin());
  const double lo = 0.100 * c30.min_diameter / c30.mean_diameter, hi = 0.100 * c30.max_diameter / c30.mean_diameter;
  double dmin = 1e9, dmax = 0.0, sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.division[k] == wall) {
      const double d = 2.0 * a.radius[k];
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
      sum += d;
      ++n;
    }
  ASSERT_GT(n, 150);
  // Drawn uniformly from [lo, hi]: with ~200 discs the extremes come within 2% of the bounds.
  EXPECT_GE(dmin, lo * (1 - 1e-9));
  EXPECT_LE(dmax, hi * (1 + 1e-9));
  EXPECT_LT(dmin, lo * 1.02) << dmin;
  EXPECT_GT(dmax, hi * 0.98) << dmax;
  EXPECT_NEAR(0.5 * (lo + hi), 0.1005, 0.0005);  // 67.0 and 134.0 mm
  EXPECT_NEAR(sum / n, 0.5 * (lo + hi), 0.05 * (lo + hi));
  // Cohesion: × (0.2 m / 0.1 m) for the thickness, × (100 mm / 7.4639 mm) for the disc size.
  const double expected = c30.micro.cohesion * (0.2 / c30.thickness) * (0.100 / c30.mean_diameter);
  EXPECT_NEAR(sc.model.materials[static_cast<std::size_t>(wall)].cohesion / expected, 1.0, 1e-12);
  // The grading is the calibration's, so only the size change is warned of.
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_NE(sc.warnings[0].find("calibrated at particle size"), std::string::npos) << sc.warnings[0];

  // A lattice-calibrated material gives a lattice of D.
  const std::string lattice = "structure: {template: wall, width: 1.0 m, height: 0.5 m, thickness: 0.1 m,\n"
                              "  packing: {diameter: 50 mm}}\n"
                              "materials: {wall: " + kMaterials + "c30-triangular.material.yaml}\n"
                              "load: {gravity: on}\nduration: 1 ms\n";
  const app::Scenario tri = app::load_scenario_text(lattice, "s.yaml");
  for (std::size_t k = 0; k < tri.model.assembly.size(); ++k) ASSERT_DOUBLE_EQ(tri.model.assembly.radius[k], 0.025);
  EXPECT_TRUE(tri.warnings.empty());

  // Inline materials record no packing: `kind` is then required, at the packing's position.
  const std::string inline_only = "structure: {template: wall, width: 1.0 m, height: 0.5 m,\n"
                                  "  packing: {diameter: 50 mm}}\n"
                                  "materials: {wall: {density: 2400 kg/m3, kn_pore: 1e9 N/m, ks_pore: 0 N/m,\n"
                                  "  kn_contact: 1e9 N/m, ks_contact: 0 N/m}}\n"
                                  "load: {gravity: on}\nduration: 1 ms\n";
  const std::string msg = error_of(inline_only);
  EXPECT_EQ(msg.rfind("s.yaml:2:12: structure.packing: expected `kind: triangular` or `kind: random`", 0), 0u) << msg;
}
