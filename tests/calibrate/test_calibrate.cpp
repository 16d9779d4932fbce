// The whole calibration on small specimens: it recovers known micro-parameters, and it says so
// plainly when f'c/f_t is out of the model's reach.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "calibrate/calibrate.hpp"
#include "small_mix.hpp"

namespace mc = mdem::calibrate;

using mdem::test::small_mix;
using mdem::test::test_options;

TEST(Eurocode, MeanTensileStrength) {
  // C30/37: f_cm = 38 MPa, f_ck = 30 MPa, f_ctm = 0.30·30^(2/3) = 2.896 MPa (EN 1992-1-1 table 3.1: 2.9).
  EXPECT_NEAR(mc::eurocode_tensile_strength(38e6) / 1e6, 2.8965, 1e-4);
  // C50/60: f_ck = 50 → 4.07 MPa.
  EXPECT_NEAR(mc::eurocode_tensile_strength(58e6) / 1e6, 4.0716, 1e-4);
}

TEST(Calibrate, RecoversKnownMicroParameters) {
  // Targets measured at a known (C, β); the calibration starts from another cohesion and must
  // find both within 5%. The shear ratio and α are given, so only β, C and the scale are free.
  // Dashpots at 0.6 of critical (default 0.5) smooth f'c(κ) on these small specimens: f'c/f_t
  // then rises monotonically over κ = 2.2 ... 3.1 (slope d ln(f'c/f_t)/d ln κ ≈ 0.6 near 2.4).
  mc::Mix mix = small_mix();
  mix.dashpot_ratio = 0.6;
  mc::CalibrationOptions o = test_options();
  const std::vector<mc::LabSpecimen> specimens = mc::make_specimens(mix, o.threads);
  mc::ElasticInput in = mc::calibration_input(mix, specimens, 1.5);
  const double kappa = 2.4, eps = 1.2e-4, shear = 0.35;
  in.cohesion_ratio = kappa;
  in.strain_limit = eps;
  in.shear_ratio = shear;
  in.stiffness_scale = 1.15;
  const mdem::solver::Material known = mc::material_from_elastic(in);
  // Measure again at the loading rates (set from the targets) the calibration will use.
  mc::Evaluation e = mc::evaluate(specimens, known, mix, o);
  for (int k = 0; k < 1; ++k) {
    mix.youngs_modulus = e.measured.youngs_modulus.mean;
    mix.compressive_strength = e.measured.compressive_strength.mean;
    mix.tensile_strength = e.measured.tensile_strength.mean;
    e = mc::evaluate(specimens, known, mix, o);
  }
  mix.youngs_modulus = e.measured.youngs_modulus.mean;
  mix.compressive_strength = e.measured.compressive_strength.mean;
  mix.tensile_strength = e.measured.tensile_strength.mean;
  mix.poisson_ratio = e.measured.poisson_ratio.mean;
  mix.shear_ratio = shear;
  std::printf("known: E %.2f GPa, f'c %.2f MPa, f_t %.3f MPa, f'c/f_t %.2f\n", mix.youngs_modulus / 1e9,
              mix.compressive_strength / 1e6, mix.tensile_strength / 1e6,
              mix.compressive_strength / mix.tensile_strength);

  o.start_cohesion_ratio = 1.25;  // half the known value
  // Tighter than the default 3%, so the parameters must be close.
  o.strength_tolerance = 0.015;
  o.modulus_tolerance = 0.015;
  o.max_evaluations = 12;
  const mc::Calibration c = mc::calibrate(mix, o);
  for (const std::string& line : c.log) std::printf("%s\n", line.c_str());
  // With the shear at the middle of the gap (physics version 3) f'c/f_t is flatter in κ near the
  // known point: fits 11 and 12 of the log move κ by 2% and the ratio by 0.4%, so the 1.5% strength
  // tolerance leaves κ free by up to ~7% (measured 5.3% off with the targets met within 0.5%).
  EXPECT_NEAR(c.cohesion_ratio / kappa, 1.0, 0.08);
  EXPECT_NEAR(c.strain_limit / eps, 1.0, 0.05);
  EXPECT_NEAR(c.material.cohesion / known.cohesion, 1.0, 0.05);
  EXPECT_NEAR((c.material.beta - 1.0) / (known.beta - 1.0), 1.0, 0.05);
  EXPECT_NEAR(c.material.kn_pore / known.kn_pore, 1.0, 0.05);
}

TEST(Calibrate, SaysPlainlyWhenTheRatioIsOutOfReach) {
  // f'c/f_t = 2 (a steel-like ratio) is below what the model reaches at α = 1.5 (about 3 with
  // the lowest cohesion): not reached, a note with the reachable range, and the nearest fit.
  mc::Mix mix = small_mix();
  mix.seeds = {1, 2};
  mix.tensile_strength = 15e6;
  mc::CalibrationOptions o = test_options();
  o.max_evaluations = 1;
  const mc::Calibration c = mc::calibrate(mix, o);
  for (const std::string& line : c.log) std::printf("%s\n", line.c_str());
  EXPECT_FALSE(c.reached);
  ASSERT_EQ(c.ratio_ranges.size(), 1u);
  EXPECT_GT(c.ratio_ranges[0].low, 2.0);
  EXPECT_NE(c.note.find("out of reach"), std::string::npos) << c.note;
  EXPECT_NE(c.note.find("the model reaches"), std::string::npos) << c.note;
  // The nearest fit splits the misfit between the strengths (priority both): f'c above, f_t
  // below the target.
  EXPECT_LT(c.measured.tensile_strength.mean, mix.tensile_strength);
  EXPECT_GT(c.measured.compressive_strength.mean, mix.compressive_strength);
}

TEST(Calibrate, RejectsInconsistentMixes) {
  mc::Mix mix = small_mix();
  mix.tensile_strength = 40e6;  // f_t ≥ f'c
  EXPECT_THROW(mc::calibrate(mix, {}), std::invalid_argument);
  mix = small_mix();
  mix.poisson_ratio = 0.5;
  EXPECT_THROW(mc::calibrate(mix, {}), std::invalid_argument);
  mix = small_mix();
  mix.seeds.clear();
  EXPECT_THROW(mc::calibrate(mix, {}), std::invalid_argument);
}

TEST(Evaluate, SameResultsForAnyThreadCount) {
  // Each virtual test is one single-threaded Simulation; the threads only share out the tests,
  // and the results are gathered by index, so --threads changes nothing, bit for bit.
  mc::Mix mix = small_mix();
  mix.seeds = {1, 2};
  const std::vector<mc::LabSpecimen> specimens = mc::make_specimens(mix, 1);
  const mdem::solver::Material m = mc::material_from_elastic(mc::calibration_input(mix, specimens, 1.5));
  mc::CalibrationOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const mc::Evaluation a = mc::evaluate(specimens, m, mix, one), b = mc::evaluate(specimens, m, mix, two);
  ASSERT_EQ(a.tests.size(), b.tests.size());
  for (std::size_t k = 0; k < a.tests.size(); ++k) {
    EXPECT_EQ(a.tests[k].compression.peak_stress, b.tests[k].compression.peak_stress);
    EXPECT_EQ(a.tests[k].tension.peak_stress, b.tests[k].tension.peak_stress);
    EXPECT_EQ(a.tests[k].compression.curve.stress, b.tests[k].compression.curve.stress);
  }
}

// Stage 5 (docs/calibration.md, "Fracture energy"): with a G_f target the calibration fits the
// crack factor so that the tension tests' work of fracture (RILEM: the area under the load–
// displacement curve over the ligament, to 2% of the peak) is the target within its 10%; and
// measure_fracture_energy of the written material gives the reported value back (the same
// tests run again, bit for bit).
TEST(Calibrate, FitsTheFractureEnergyOfTheTensionTail) {
  mc::Mix mix = small_mix({1, 2, 3});
  mix.fracture_energy = mc::fib_fracture_energy(38e6);  // 73·38^0.18 = 140.50 J/m² (C30/37's f_cm)
  EXPECT_NEAR(mix.fracture_energy, 140.50, 0.01);
  mc::CalibrationOptions o = test_options();
  const mc::Calibration c = mc::calibrate(mix, o);
  ASSERT_GT(c.material.softening_opening, (c.material.beta - 1.0) * 0.008);  // it softens at every spring length here
  EXPECT_NEAR(c.measured.fracture_energy.mean / mix.fracture_energy, 1.0, o.fracture_energy_tolerance);
  // The strengths of this 70-disc mix with softening springs are not reached (f'c −12.7%, f_t
  // +13.7%: its f'c/f_t stays near 7.9 against 10.3, docs/calibration.md §11); the result must say so.
  const double ec = c.measured.compressive_strength.mean / mix.compressive_strength - 1.0;
  const double et = c.measured.tensile_strength.mean / mix.tensile_strength - 1.0;
  EXPECT_EQ(c.reached, std::abs(ec) <= o.strength_tolerance && std::abs(et) <= o.strength_tolerance) << c.note;
  if (!c.reached) {
    EXPECT_NE(c.note.find("targets not met"), std::string::npos) << c.note;
  }
  const mc::FractureEnergy again =
      mc::measure_fracture_energy(mc::make_specimens(mix, 2), c.material, mix, o);
  EXPECT_EQ(again.reached, 3);
  EXPECT_DOUBLE_EQ(again.energy.mean, c.measured.fracture_energy.mean);
  std::printf("G_f %.1f J/m2 (target %.1f), crack factor %.3f, u_f %.3g m\n", c.measured.fracture_energy.mean,
              mix.fracture_energy, c.crack_factor, c.material.softening_opening);
}

TEST(Calibrate, FitsTheStrainAtPeakWithThePoreSpringsCompressiveCurve) {
  // Targets measured on a known material whose pore-springs yield in compression (k = 1.05,
  // ε_p = 7·(β − 1), four times the cohesion ratio of RecoversKnownMicroParameters); the calibration
  // starts from linear springs, which peak near f'c/E, and stage 6 must find a curve that puts
  // ε_c1 within its 10% with E and both strengths kept within theirs.
  mc::Mix mix = small_mix({1, 2, 3});
  mix.specimen.width = 0.060;  // 2.25 times the small mix's area (about 160 discs a seed)
  mix.specimen.height = 0.120;
  mix.dashpot_ratio = 0.6;
  mc::CalibrationOptions o = test_options();
  const std::vector<mc::LabSpecimen> specimens = mc::make_specimens(mix, o.threads);
  mc::ElasticInput in = mc::calibration_input(mix, specimens, 1.5);
  in.cohesion_ratio = 9.6;
  in.strain_limit = 1.0e-4;
  in.shear_ratio = 0.35;
  mdem::solver::Material known = mc::material_from_elastic(in);
  known.compression_shape = 1.05;
  known.compression_peak_strain = 7.0 * in.strain_limit;
  mix.strain_at_peak = 2e-3;  // sets the compression test's rate; measured again below at the targets' rate
  mc::Evaluation e = mc::evaluate(specimens, known, mix, o);
  for (int k = 0; k < 2; ++k) {
    mix.youngs_modulus = e.measured.youngs_modulus.mean;
    mix.compressive_strength = e.measured.compressive_strength.mean;
    mix.tensile_strength = e.measured.tensile_strength.mean;
    mix.strain_at_peak = e.measured.strain_at_peak.mean;
    e = mc::evaluate(specimens, known, mix, o);
  }
  // ν stays the elastic 0.2: the 10–40% secant's ν of yielding springs is not an elastic value
  // (above 1/3 here), and the shear ratio is given anyway.
  mix.shear_ratio = 0.35;
  const double linear_peak = mix.compressive_strength / mix.youngs_modulus;
  std::printf("known: E %.2f GPa, f'c %.2f MPa, f_t %.3f MPa, strain at peak %.3f permil (f'c/E %.3f permil)\n",
              mix.youngs_modulus / 1e9, mix.compressive_strength / 1e6, mix.tensile_strength / 1e6,
              mix.strain_at_peak * 1e3, linear_peak * 1e3);
  // The known curve must matter, or the test shows nothing: ε_c1 well beyond the linear spring's f'c/E.
  ASSERT_GT(mix.strain_at_peak, 1.6 * linear_peak);
  // On the small mix's 70-disc specimens the three seeds' mean f_t jumped by 6% between cohesion
  // ratios 0.5% apart, where a crack path branches (stage 6's trials at κ = 5.97 ... 6.01 gave f_t
  // −2.4% ... −8.6%); these larger ones jump less, but the strengths are held to 6%, not 3%.
  o.strength_tolerance = 0.06;
  const mc::Calibration c = mc::calibrate(mix, o);
  for (const std::string& line : c.log) std::printf("%s\n", line.c_str());
  EXPECT_TRUE(c.reached) << c.note;
  EXPECT_NEAR(c.measured.strain_at_peak.mean / mix.strain_at_peak, 1.0, o.strain_at_peak_tolerance);
  EXPECT_NEAR(c.measured.compressive_strength.mean / mix.compressive_strength, 1.0, o.strength_tolerance);
  EXPECT_NEAR(c.measured.tensile_strength.mean / mix.tensile_strength, 1.0, o.strength_tolerance);
  EXPECT_NEAR(c.measured.youngs_modulus.mean / mix.youngs_modulus, 1.0, o.modulus_tolerance);
  EXPECT_GT(c.material.compression_peak_strain, 0.0);
  EXPECT_DOUBLE_EQ(c.material.compression_shape, 1.05);
}
