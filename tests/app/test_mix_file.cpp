// mix.yaml: values with units, defaults, and one located line for every bad mix.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "app/mix_file.hpp"
#include "mdem/input_error.hpp"
#include "scratch_dir.hpp"

namespace ma = mdem::app;

namespace {

const char* kC30 = R"(mix: C30/37
youngs_modulus: 33 GPa
poisson_ratio: 0.2
density: 2400 kg/m3
compressive_strength: 30 MPa
tensile_strength: 2.9 MPa
gravel: {min_diameter: 5 mm, max_diameter: 10 mm}
specimen: {width: 100 mm, height: 200 mm}
seeds: [1, 2, 3]
)";

// The error message of parsing `text`, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    ma::parse_mix(text, "mix.yaml");
  } catch (const mdem::InputError& e) {
    return e.what();
  }
  return "";
}

// "mix.yaml:L:C: key: ..." on one line.
void expect_located(const std::string& message, const std::string& key, int line) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  const std::regex located("^mix\\.yaml:([0-9]+):([0-9]+): (.*)$");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(message, m, located)) << message;
  EXPECT_EQ(std::stoi(m[1]), line) << message;
  EXPECT_EQ(m[3].str().rfind(key, 0), 0u) << message;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST(MixFile, ReadsTheDesignSketchInSI) {
  const mdem::calibrate::Mix m = ma::parse_mix(kC30, "c30.mix.yaml");
  EXPECT_EQ(m.name, "C30/37");
  EXPECT_DOUBLE_EQ(m.youngs_modulus, 33e9);
  EXPECT_DOUBLE_EQ(m.poisson_ratio, 0.2);
  EXPECT_DOUBLE_EQ(m.density, 2400.0);
  EXPECT_DOUBLE_EQ(m.compressive_strength, 30e6);
  EXPECT_DOUBLE_EQ(m.tensile_strength, 2.9e6);
  EXPECT_FALSE(m.tensile_from_eurocode);
  EXPECT_DOUBLE_EQ(m.specimen.sizes.min_diameter, 0.005);
  EXPECT_DOUBLE_EQ(m.specimen.sizes.max_diameter, 0.010);
  EXPECT_DOUBLE_EQ(m.specimen.width, 0.1);
  EXPECT_DOUBLE_EQ(m.specimen.height, 0.2);
  EXPECT_EQ(m.seeds, (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(m.plane, mdem::calibrate::PlaneMode::plane_stress);
  EXPECT_FALSE(m.alpha.has_value());
}

TEST(MixFile, DefaultsTensileStrengthToEurocode) {
  // f'c = 38 MPa → f_ck = 30 MPa → f_ctm = 0.30·30^(2/3) = 2.90 MPa.
  const std::string text = replaced(replaced(kC30, "tensile_strength: 2.9 MPa\n", ""), "30 MPa", "38 MPa");
  const mdem::calibrate::Mix m = ma::parse_mix(text, "mix.yaml");
  EXPECT_TRUE(m.tensile_from_eurocode);
  EXPECT_NEAR(m.tensile_strength / 1e6, 2.8965, 1e-4);
  // Beyond C50/60 the default does not hold: say so.
  const std::string high = replaced(replaced(kC30, "tensile_strength: 2.9 MPa\n", ""), "30 MPa", "90 MPa");
  EXPECT_NE(error_of(high).find("give tensile_strength"), std::string::npos) << error_of(high);
}

TEST(MixFile, DefaultsStrainAtPeakToEurocodeAndNoneLeavesItUnfitted) {
  // EC2 table 3.1: ε_c1 = 0.7·f_cm^0.31 ‰; 30 MPa → 0.7·30^0.31 = 2.0091 ‰ (kC30 gives none).
  const mdem::calibrate::Mix m = ma::parse_mix(kC30, "mix.yaml");
  EXPECT_TRUE(m.strain_at_peak_from_eurocode);
  EXPECT_NEAR(m.strain_at_peak * 1e3, 2.0091, 1e-4);
  const mdem::calibrate::Mix none = ma::parse_mix(std::string(kC30) + "strain_at_peak: none\n", "mix.yaml");
  EXPECT_EQ(none.strain_at_peak, 0.0);
  EXPECT_FALSE(none.strain_at_peak_from_eurocode);
  EXPECT_NE(error_of(std::string(kC30) + "strain_at_peak: lots\n").find("strain_at_peak"), std::string::npos);
}

TEST(MixFile, ReadsGradingSeedsCountModelAndSteel) {
  const std::string text = replaced(replaced(kC30, "gravel: {min_diameter: 5 mm, max_diameter: 10 mm}",
                                             "gravel:\n  grading:\n    - {diameter: 4 mm, passing: 0}\n"
                                             "    - {diameter: 8 mm, passing: 60%}\n    - {diameter: 12 mm, passing: 100%}"),
                                    "seeds: [1, 2, 3]", "seeds: 4\nplane: plane_strain\nstrain_at_peak: 2.2 ‰\n"
                                                        "model: {bonding_range: 1.4, pore_share: 0.7}\npriority: tensile");
  const mdem::calibrate::Mix m = ma::parse_mix(text, "mix.yaml");
  ASSERT_EQ(m.specimen.sizes.grading_diameter.size(), 3u);
  EXPECT_DOUBLE_EQ(m.specimen.sizes.grading_passing[1], 0.6);
  EXPECT_EQ(m.seeds, (std::vector<uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(m.plane, mdem::calibrate::PlaneMode::plane_strain);
  EXPECT_NEAR(m.strain_at_peak, 2.2e-3, 1e-15);
  ASSERT_TRUE(m.alpha.has_value());
  EXPECT_DOUBLE_EQ(*m.alpha, 1.4);
  EXPECT_DOUBLE_EQ(m.pore_share, 0.7);
  EXPECT_EQ(m.priority, mdem::calibrate::Priority::tensile);

  const mdem::calibrate::Mix steel = ma::parse_mix(
      "mix: B500\nyoungs_modulus: 200 GPa\npoisson_ratio: 0.3\ndensity: 7850 kg/m3\nyield_strength: 500 MPa\n",
      "steel.mix.yaml");
  EXPECT_DOUBLE_EQ(steel.tensile_strength, 500e6);
  EXPECT_DOUBLE_EQ(steel.compressive_strength, 0.0);
}

TEST(MixFile, BadMixesGiveOneLocatedLine) {
  // ν ≥ 0.5 (line 3, the value's column)
  {
    const std::string e = error_of(replaced(kC30, "poisson_ratio: 0.2", "poisson_ratio: 0.5"));
    expect_located(e, "poisson_ratio:", 3);
    EXPECT_NE(e.find("got \"0.5\""), std::string::npos) << e;
  }
  // ν within (−1, 0.5) but above what a disc sheet can do in plane stress
  expect_located(error_of(replaced(kC30, "poisson_ratio: 0.2", "poisson_ratio: 0.4")), "poisson_ratio:", 3);
  // E ≤ 0
  {
    const std::string e = error_of(replaced(kC30, "33 GPa", "-33 GPa"));
    expect_located(e, "youngs_modulus: expected a pressure from 0.01 to 1000 GPa", 2);
    EXPECT_EQ(e.rfind("mix.yaml:2:17: ", 0), 0u) << e;
  }
  expect_located(error_of(replaced(kC30, "33 GPa", "0 GPa")), "youngs_modulus:", 2);
  // f_t ≥ f'c
  {
    const std::string e = error_of(replaced(kC30, "2.9 MPa", "30 MPa"));
    expect_located(e, "tensile_strength: expected less than compressive_strength", 6);
  }
  // missing field: reported at the map that should hold it
  {
    const std::string e = error_of(replaced(kC30, "density: 2400 kg/m3\n", ""));
    EXPECT_NE(e.find("missing required key `density`"), std::string::npos) << e;
    EXPECT_EQ(e.rfind("mix.yaml:1:1: ", 0), 0u) << e;
  }
  // unit-less values
  {
    const std::string e = error_of(replaced(kC30, "33 GPa", "33"));
    expect_located(e, "youngs_modulus: expected a pressure", 2);
    EXPECT_NE(e.find("with a unit"), std::string::npos) << e;
  }
  expect_located(error_of(replaced(kC30, "min_diameter: 5 mm", "min_diameter: 5")), "gravel.min_diameter:", 7);
  // wrong unit, misspelt key, max < min, too small a specimen
  expect_located(error_of(replaced(kC30, "2400 kg/m3", "2400 MPa")), "density:", 4);
  expect_located(error_of(replaced(kC30, "seeds:", "sedes:")), "unknown key `sedes`", 9);
  expect_located(error_of(replaced(kC30, "max_diameter: 10 mm", "max_diameter: 4 mm")), "gravel.max_diameter:", 7);
  expect_located(error_of(replaced(kC30, "width: 100 mm", "width: 30 mm")), "specimen:", 8);
}

TEST(MixFile, CalibrateExitsWithStatusTwoOnABadMix) {
  // The CLI prints the one line and exits 2 (docs/input-format.md, "Errors").
  const mdem::test::ScratchDir dir;
  const auto mix = dir / "bad.mix.yaml";
  std::ofstream(mix) << replaced(kC30, "poisson_ratio: 0.2", "poisson_ratio: 0.5");
  const std::string cmd = std::string(MDEM_BINARY) + " calibrate " + mix.string() + " -o " +
                          (dir / "bad.material.yaml").string() + " 2> " + (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream err(dir / "err.txt");
  std::string line;
  std::getline(err, line);
  EXPECT_NE(line.find("bad.mix.yaml:3:16: poisson_ratio:"), std::string::npos) << line;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.material.yaml"));
}
