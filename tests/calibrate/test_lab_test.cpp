// Virtual lab tests: curve analysis, the wave-speed stiffness in a virtual test, quasi-static rate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "calibrate/calibrate.hpp"
#include "calibrate/elastic.hpp"
#include "calibrate/lab_test.hpp"

namespace mc = mdem::calibrate;

namespace {

constexpr double kE = 33e9, kNu = 0.2, kRho = 2400.0;

// The wave-speed springs for a specimen, at its own bond density (docs/calibration.md).
mdem::solver::Material derived(const mc::LabSpecimen& s, double alpha, double pore_share) {
  const double m = s.max_diameter;
  int32_t div = 0;
  for (std::size_t k = 0; k < s.assembly.division_names.size(); ++k)
    if (s.assembly.division_names[k] == "specimen") div = static_cast<int32_t>(k);
  double zmax = 0.0;
  for (std::size_t k = 0; k < s.assembly.size(); ++k) zmax = std::max(zmax, s.assembly.z[k]);
  const mc::BondDensity S = mc::bond_density(s.assembly, div, alpha, m, m, s.width - m, zmax - m);
  mc::ElasticInput in;
  in.youngs_modulus = kE;
  in.poisson_ratio = kNu;
  in.density = kRho;
  in.thickness = s.assembly.thickness;
  in.mean_diameter = s.mean_diameter;
  in.packing_fraction = s.packing_fraction;
  in.bond_density = S.bonds;
  in.touching_density = S.touching;
  in.pore_share = pore_share;
  in.alpha = alpha;
  in.dashpot_ratio = 0.5;
  return mc::material_from_elastic(in);
}

// An elastic test (unbreakable bonds) to 3e-4 in 40 bar-wave transits.
mc::LabResult elastic(const mc::LabSpecimen& s, mdem::solver::Material m,
                      mc::LabTestKind kind = mc::LabTestKind::compression) {
  m.beta = 2.0;
  m.cohesion = 1e30;
  mc::LabSettings ls;
  ls.strain_rate = mc::quasi_static_strain_rate(3e-4, s.height, std::sqrt(kE / kRho), 40.0);
  ls.max_strain = 3e-4;
  ls.sample_strain = 3e-6;
  return mc::run_lab_test(s, m, kind, ls);
}

}  // namespace

TEST(AnalyseCurve, SecantModulusAndPoissonOfAParabola) {
  // σ = E·ε·(1 − ε/(2ε_p)) peaks at ε_p with σ_p = E·ε_p/2; lateral = 0.25·gauge strain.
  // The stress σ is reached at ε = ε_p(1 − sqrt(1 − 2σ/(E·ε_p))).
  const double E = 30e9, ep = 2e-3;
  mc::LabResult r;
  r.kind = mc::LabTestKind::compression;
  for (int k = 0; k <= 20000; ++k) {
    const double e = 3e-3 * k / 20000.0;
    r.curve.time.push_back(k);
    r.curve.strain.push_back(e);
    r.curve.gauge_strain.push_back(e);
    r.curve.stress.push_back(E * e * (1.0 - e / (2.0 * ep)));
    r.curve.lateral_strain.push_back(0.25 * e);
  }
  mc::analyse_curve(r);
  const double sp = E * ep / 2.0;
  auto strain_at = [&](double s) { return ep * (1.0 - std::sqrt(1.0 - 2.0 * s / (E * ep))); };
  const double secant = 0.3 * sp / (strain_at(0.4 * sp) - strain_at(0.1 * sp));
  // Sampling at 1.5e-7 strain, linear interpolation of a parabola: error ~ (Δε/ε)² ≈ 1e-6.
  EXPECT_NEAR(r.peak_stress / sp, 1.0, 1e-6);
  EXPECT_NEAR(r.strain_at_peak / ep, 1.0, 1e-4);
  EXPECT_NEAR(r.youngs_modulus / secant, 1.0, 1e-5);
  EXPECT_NEAR(r.poisson_ratio, 0.25, 1e-9);
}

TEST(VirtualTest, WaveSpeedStiffnessGivesTheLatticeModulusAndPoissonRatio) {
  // On a triangular lattice the affine field is the exact equilibrium (every disc is a centre of
  // symmetry), so the Vp/Vs springs give the target E up to the finite specimen (12 discs wide:
  // free edges, grips): within 10% (measured −1.6%).
  //
  // ν is the lattice's. Per bond at angle θ, C_xxxx gets kn·c⁴ + ks·c²s² and C_xxzz gets
  // (kn − ks)·c²s², and uniaxial stress along z gives ν = C_xxzz / C_xxxx. Equal bonds at 0°, ±60°
  // give DESIGN's ν = (kn − ks)/(3kn + ks), 0.2 here. But the element springs (a share 1 − w of
  // each pair's stiffness) act only while discs overlap. In tension the horizontal pairs close
  // and the inclined ones open, so the inclined pairs keep only the pore share w of kn and ks:
  //   ν_t = 3w(kn − ks) / (8kn + w(kn + 3ks))                             (0.1667)
  // In compression the horizontal pairs open, and their ks does not enter ν (c·s = 0 at 0°):
  //   ν_c = 3(kn − b·ks) / (8w·kn + kn + 3b·ks),  b = w … 1                (0.268 … 0.238)
  // where b is the share of ks that acts on the closing inclined pairs: all of it while their
  // contacts stick, only w if the contacts slipped during the start-up transient.
  // (Measured: ν_t 0.1659, ν_c 0.256.) Without element springs (w = 1) the same specimen gives
  // 0.1988 for 0.2, so the free edges and grips shift ν by under 1%: 2% is the tolerance.
  mc::SpecimenGeometry g;
  g.triangular = true;
  g.diameter = 0.008;
  const mc::LabSpecimen s = mc::make_lab_specimen(g, 1);
  const double w = 0.8;
  const mdem::solver::Material m = derived(s, 1.5, w);
  // The composite springs of a touching pair (pore + element): the lattice's kn, ks.
  const double kn = m.kn_pore + m.kn_contact, ks = m.ks_pore + m.ks_contact;
  ASSERT_NEAR((kn - ks) / (3.0 * kn + ks), kNu, 1e-9);  // the springs are the lattice inversion of ν
  const double nu_t = 3.0 * w * (kn - ks) / (8.0 * kn + w * (kn + 3.0 * ks));
  const double nu_c_stick = 3.0 * (kn - ks) / (8.0 * w * kn + kn + 3.0 * ks);
  const double nu_c_slip = 3.0 * (kn - w * ks) / (8.0 * w * kn + kn + 3.0 * w * ks);

  const mc::LabResult c = elastic(s, m);
  ASSERT_TRUE(c.failure.empty()) << c.failure;
  const mc::LabResult t = elastic(s, m, mc::LabTestKind::tension);
  ASSERT_TRUE(t.failure.empty()) << t.failure;
  std::printf("lattice: E %.2f GPa (target 33); nu compression %.4f (%.4f ... %.4f), tension %.4f (%.4f)\n",
              c.youngs_modulus / 1e9, c.poisson_ratio, nu_c_stick, nu_c_slip, t.poisson_ratio, nu_t);
  EXPECT_NEAR(c.youngs_modulus / kE, 1.0, 0.10);
  EXPECT_NEAR(t.poisson_ratio / nu_t, 1.0, 0.02);
  EXPECT_GT(c.poisson_ratio, nu_c_stick * 0.98);
  EXPECT_LT(c.poisson_ratio, nu_c_slip * 1.02);
}

TEST(VirtualTest, WaveSpeedStiffnessOnARandomPacking) {
  // A random packing relaxes non-affinely, so the affine Vp/Vs springs are too soft (measured
  // −4.5% at α = 1.5; the calibrator's elastic stage corrects it): within 10%, every seed.
  std::vector<double> E;
  for (uint64_t seed : {1, 2, 3}) {
    const mc::LabSpecimen s = mc::make_lab_specimen({}, seed);
    const mc::LabResult r = elastic(s, derived(s, 1.5, 0.8));
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    E.push_back(r.youngs_modulus);
    EXPECT_NEAR(r.youngs_modulus / kE, 1.0, 0.10) << "seed " << seed;
  }
  const mc::Stats st = mc::stats(E);
  std::printf("random packing: E %.2f ± %.2f GPa (target 33)\n", st.mean / 1e9, st.std / 1e9);
  EXPECT_NEAR(st.mean / kE, 1.0, 0.10);
}

TEST(VirtualTest, HalvingTheLoadingRateChangesThePeakByLessThanTwoPercent) {
  // C30-like parameters on the default specimen (100 mm x 200 mm, 5-10 mm gravel), three seeds;
  // the rate is the calibrator's default (peak after 160 bar-wave transits in compression, 80 in
  // tension), then halved. One seed's peak may move by a few percent (its crack path branches),
  // the mean by less than 2%.
  mc::Mix mix;
  mix.youngs_modulus = kE;
  mix.compressive_strength = 30e6;
  mix.tensile_strength = 2.9e6;
  std::vector<mc::LabSpecimen> specimens;
  for (uint64_t seed : {1, 2, 3}) specimens.push_back(mc::make_lab_specimen(mix.specimen, seed));
  mdem::solver::Material m = derived(specimens[0], 1.5, 0.8);
  m.kn_pore *= 1.2;
  m.ks_pore *= 1.2;
  m.kn_contact *= 1.2;
  m.ks_contact *= 1.2;
  m.beta = 1.0 + 1.38e-4;
  m.cohesion = 3.0 * m.kn_pore * 1.38e-4 * specimens[0].mean_diameter;
  mc::CalibrationOptions o;
  o.threads = 2;
  const mc::Evaluation full = mc::evaluate(specimens, m, mix, o, 1.0);
  const mc::Evaluation half = mc::evaluate(specimens, m, mix, o, 0.5);
  const double dc = half.measured.compressive_strength.mean / full.measured.compressive_strength.mean - 1.0;
  const double dt = half.measured.tensile_strength.mean / full.measured.tensile_strength.mean - 1.0;
  std::printf("f'c %.2f -> %.2f MPa (%+.2f%%), f_t %.3f -> %.3f MPa (%+.2f%%)\n",
              full.measured.compressive_strength.mean / 1e6, half.measured.compressive_strength.mean / 1e6, 100 * dc,
              full.measured.tensile_strength.mean / 1e6, half.measured.tensile_strength.mean / 1e6, 100 * dt);
  EXPECT_LT(std::abs(dc), 0.02);
  EXPECT_LT(std::abs(dt), 0.02);
}
