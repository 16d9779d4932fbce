// material.yaml: round trip, located errors, scaling to another thickness, size and packing,
// and `mdem calibrate` end to end on a tiny mix.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/calibrate_command.hpp"
#include "app/material_file.hpp"
#include "mdem/input_error.hpp"
#include "scratch_dir.hpp"

namespace ma = mdem::app;
namespace fs = std::filesystem;

namespace {

ma::MaterialFile sample() {
  ma::MaterialFile m;
  m.name = "C30/37";
  m.micro.density = 2400.0;
  m.micro.packing_fraction = 0.82;
  m.micro.kn_pore = 2.4e9;
  m.micro.ks_pore = 0.9e9;
  m.micro.kn_contact = 0.6e9;
  m.micro.ks_contact = 0.22e9;
  m.micro.alpha = 1.5;
  m.micro.beta = 1.000145;
  m.micro.cohesion = 7.5e3;
  m.micro.pore_friction = 0.5;
  m.micro.contact_friction = 0.5;
  m.micro.dashpot_ratio = 0.5;
  m.micro.compression_peak_strain = 7.25e-4;
  m.micro.compression_shape = 2.9;
  m.thickness = 0.1;
  m.mean_diameter = 0.0075;
  m.min_diameter = 0.005;
  m.max_diameter = 0.01;
  m.packing = "random";
  m.specimen_width = 0.1;
  m.specimen_height = 0.2;
  m.seeds = {1, 2, 3};
  m.derivation = ma::Derivation{3784.6, 2393.6, 3.77, 0.8, 0.37, 1.2, 1.45e-4, 3.2};
  ma::MaterialProperties t;
  t.youngs_modulus = 33e9;
  t.poisson_ratio = 0.2;
  t.compressive_strength = 30e6;
  t.tensile_strength = 2.9e6;
  m.target = t;
  ma::MaterialProperties meas = t;
  meas.youngs_modulus_std = 0.7e9;
  meas.compressive_strength_std = 3e6;
  meas.strain_at_peak = 1.1e-3;
  meas.strain_at_peak_std = 0.1e-3;
  meas.tensile_modulus = 29e9;
  m.measured = meas;
  ma::FitRecord f;
  f.algorithm = "LN_BOBYQA";
  f.evaluations = 7;
  f.fit_evaluations = 5;
  f.simulations = 57;
  f.wall_time = 18.5;
  f.objective = 1e-5;
  f.reachable_ratio_low = 4.1;
  f.reachable_ratio_high = 30.3;
  f.note = "a \"quoted\" note";
  m.fit = f;
  m.curves = {"c30.curves.csv", "c30.curves.h5"};
  return m;
}

std::string error_of(const fs::path& p) {
  try {
    ma::load_material_file(p.string());
  } catch (const mdem::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MaterialFile, RoundTripKeepsEveryField) {
  const mdem::test::ScratchDir dir;
  const ma::MaterialFile m = sample();
  ma::write_material_file((dir / "c30.material.yaml").string(), m);
  EXPECT_FALSE(fs::exists(dir / "c30.material.yaml.partial"));
  const ma::MaterialFile r = ma::load_material_file((dir / "c30.material.yaml").string());
  EXPECT_EQ(r.name, m.name);
  // %.10g in the file: 1e-9 relative.
  EXPECT_NEAR(r.micro.kn_pore / m.micro.kn_pore, 1.0, 1e-9);
  EXPECT_NEAR(r.micro.beta, m.micro.beta, 1e-9);
  EXPECT_NEAR(r.micro.cohesion, m.micro.cohesion, 1e-6);
  EXPECT_DOUBLE_EQ(r.micro.dashpot_ratio, 0.5);
  EXPECT_DOUBLE_EQ(r.micro.compression_peak_strain, 7.25e-4);  // the compressive curve (laws/pore_spring.hpp)
  EXPECT_DOUBLE_EQ(r.micro.compression_shape, 2.9);
  EXPECT_DOUBLE_EQ(r.thickness, 0.1);
  EXPECT_DOUBLE_EQ(r.mean_diameter, 0.0075);
  EXPECT_EQ(r.packing, "random");
  EXPECT_EQ(r.plane, "plane_stress");
  EXPECT_EQ(r.seeds, m.seeds);
  ASSERT_TRUE(r.derivation && r.target && r.measured && r.fit);
  EXPECT_DOUBLE_EQ(r.derivation->cohesion_ratio, 3.2);
  EXPECT_DOUBLE_EQ(r.target->tensile_strength, 2.9e6);
  EXPECT_DOUBLE_EQ(r.measured->compressive_strength_std, 3e6);
  EXPECT_DOUBLE_EQ(r.measured->tensile_modulus, 29e9);
  EXPECT_EQ(r.fit->algorithm, "LN_BOBYQA");
  EXPECT_EQ(r.fit->evaluations, 7);
  EXPECT_EQ(r.fit->fit_evaluations, 5);
  EXPECT_DOUBLE_EQ(r.fit->wall_time, 18.5);
  EXPECT_DOUBLE_EQ(r.fit->reachable_ratio_high, 30.3);
  EXPECT_EQ(r.fit->note, m.fit->note);
  EXPECT_EQ(r.curves, m.curves);
}

TEST(MaterialFile, ErrorsAreLocated) {
  const mdem::test::ScratchDir dir;
  ma::write_material_file((dir / "m.yaml").string(), sample());
  std::stringstream text;
  text << std::ifstream(dir / "m.yaml").rdbuf();
  std::string s = text.str();
  s.replace(s.find("kn_pore: "), 9, "kn_pore: -");
  std::ofstream(dir / "bad.yaml") << s;
  const std::string e = error_of(dir / "bad.yaml");
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("micro.kn_pore: expected a positive stiffness"), std::string::npos) << e;
  EXPECT_NE(error_of(dir / "missing.yaml").find("file not found"), std::string::npos);
}

TEST(MaterialFor, ScalesWithThicknessAndDiameterAndWarns) {
  const ma::MaterialFile m = sample();
  std::vector<std::string> w;
  // Same size: springs ∝ t, cohesion ∝ t; no warning.
  const mdem::solver::Material a = ma::material_for(m, 0.3, 0.0075, &w);
  EXPECT_NEAR(a.kn_pore / (3.0 * m.micro.kn_pore), 1.0, 1e-12);
  EXPECT_NEAR(a.ks_contact / (3.0 * m.micro.ks_contact), 1.0, 1e-12);
  EXPECT_NEAR(a.cohesion / (3.0 * m.micro.cohesion), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.beta, m.micro.beta);
  EXPECT_TRUE(w.empty());
  // 25 mm discs: cohesion ∝ d too, and a warning about resolution.
  const mdem::solver::Material b = ma::material_for(m, 0.1, 0.025, &w);
  EXPECT_NEAR(b.cohesion / (m.micro.cohesion * 0.025 / 0.0075), 1.0, 1e-12);
  EXPECT_NEAR(b.kn_pore / m.micro.kn_pore, 1.0, 1e-12);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("recalibrate"), std::string::npos) << w[0];
}

TEST(MaterialFor, TriangularLatticeTakesTheLatticeSprings) {
  // On a triangular lattice the wave sees kn = E·t/(√3(1 − ν)) (plane stress), ks/kn = (1 − 3ν)/(1 + ν);
  // with pore share w the touching pairs carry k_pore + k_contact/2 on average, so
  // k_pore + k_contact = kn·2/(1 + w); φ = π/(2√3); β and the cohesion ratio carry over.
  const ma::MaterialFile m = sample();
  std::vector<std::string> w;
  const mdem::solver::Material l = ma::material_for(m, 0.2, 0.025, "triangular", &w);
  const double kn = 33e9 * 0.2 / (std::sqrt(3.0) * 0.8) / 0.9;
  EXPECT_NEAR(l.kn_pore / (0.8 * kn), 1.0, 1e-9);
  EXPECT_NEAR(l.kn_contact / (0.2 * kn), 1.0, 1e-9);
  EXPECT_NEAR(l.ks_pore / (0.8 * kn / 3.0), 1.0, 1e-9);
  EXPECT_NEAR(l.packing_fraction, 0.9069, 1e-4);
  EXPECT_NEAR(l.beta, 1.000145, 1e-12);
  EXPECT_NEAR(l.cohesion / (3.2 * l.kn_pore * 1.45e-4 * 0.025), 1.0, 1e-9);
  EXPECT_EQ(w.size(), 2u);  // size and packing
}

TEST(CalibrateCommand, WritesMaterialAndCurves) {
  // A tiny mix (two seeds of ~100 discs) end to end: material.yaml that `mdem run` can read,
  // the curves as CSV and .h5, exit status 0.
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "tiny.mix.yaml") << "mix: tiny\nyoungs_modulus: 33 GPa\npoisson_ratio: 0.2\n"
                                          "density: 2400 kg/m3\ncompressive_strength: 30 MPa\n"
                                          "tensile_strength: 2.9 MPa\ngravel: {min_diameter: 4 mm, max_diameter: 8 mm}\n"
                                          "specimen: {width: 40 mm, height: 80 mm}\nseeds: [1, 2]\n"
                                          "model: {bonding_range: 1.5}\n";
  ma::CalibrateArgs args;
  args.mix = (dir / "tiny.mix.yaml").string();
  args.output = (dir / "tiny.material.yaml").string();
  args.threads = 2;
  const int status = ma::calibrate_command(args);
  EXPECT_TRUE(status == 0);
  const ma::MaterialFile m = ma::load_material_file(args.output);
  EXPECT_EQ(m.name, "tiny");
  ASSERT_TRUE(m.target && m.measured && m.fit);
  EXPECT_EQ(m.curves, (std::vector<std::string>{"tiny.curves.csv", "tiny.curves.h5"}));
  EXPECT_TRUE(fs::exists(dir / "tiny.curves.csv"));
  EXPECT_TRUE(fs::exists(dir / "tiny.curves.h5"));
  EXPECT_FALSE(fs::exists(dir / "tiny.journal")) << "the journal of finished tests goes once the calibration is written";
  std::ifstream csv(dir / "tiny.curves.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "test,seed,time,strain,gauge_strain,stress,lateral_strain,cracks_tension,cracks_shear");
  // The file holds what the calibration measured against the mix's targets. E is fitted first
  // and meets the calibrator's 5% (measured +0.0%). Two seeds of ~100 discs and NLopt's budget
  // leave the strengths about 5% off (measured f'c −5.0%, f_t +5.3%; the file's note says so):
  // 10% is twice that. A broken law is orders off (a cracked spring that keeps its tensile
  // force gave f_t = 47 460 MPa).
  EXPECT_DOUBLE_EQ(m.target->compressive_strength, 30e6);
  EXPECT_DOUBLE_EQ(m.target->tensile_strength, 2.9e6);
  EXPECT_NEAR(m.measured->youngs_modulus / 33e9, 1.0, 0.05);
  EXPECT_NEAR(m.measured->compressive_strength / 30e6, 1.0, 0.10);
  EXPECT_NEAR(m.measured->tensile_strength / 2.9e6, 1.0, 0.10);
  // A target missed is said in the note; the note may also carry the loading-rate check (2.1%
  // with softening springs on these ~100-disc specimens), which is not a target.
  EXPECT_EQ(!m.fit->reached, m.fit->note.find("not met") != std::string::npos ||
                                 m.fit->note.find("out of reach") != std::string::npos ||
                                 m.fit->note.find("G_f") != std::string::npos ||
                                 m.fit->note.find("strain at peak") != std::string::npos)
      << m.fit->note;
  // The pore share w = k_pore/(k_pore + k_contact) of the mix (0.8 by default) is what the file holds.
  EXPECT_NEAR(m.micro.kn_pore / (m.micro.kn_pore + m.micro.kn_contact), 0.8, 1e-6);
}
