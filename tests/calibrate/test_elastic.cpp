// Wave speeds and spring constants against values worked by hand (docs/calibration.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calibrate/elastic.hpp"
#include "structures/templates.hpp"

namespace mc = mdem::calibrate;

namespace {
// C30: E = 33 GPa, ν = 0.2, ρ = 2400 kg/m3, t = 0.1 m.
constexpr double kE = 33e9, kNu = 0.2, kRho = 2400.0, kT = 0.1;
}  // namespace

TEST(WaveSpeeds, MatchHandValuesForC30) {
  // V_s = sqrt(33e9 / (2·2400·1.2)) = sqrt(5.7291667e6) = 2393.568 m/s
  // plane stress V_p = sqrt(33e9 / (2400·0.96)) = sqrt(1.4322917e7) = 3784.563 m/s
  // plane strain V_p = sqrt(33e9·0.8 / (2400·1.2·0.6)) = sqrt(1.5277778e7) = 3908.680 m/s
  const mc::WaveSpeeds ps = mc::wave_speeds(kE, kNu, kRho, mc::PlaneMode::plane_stress);
  const mc::WaveSpeeds pe = mc::wave_speeds(kE, kNu, kRho, mc::PlaneMode::plane_strain);
  // Hand values to 7 digits: 1e-6 relative.
  EXPECT_NEAR(ps.vs / 2393.568, 1.0, 1e-6);
  EXPECT_NEAR(ps.vp / 3784.563, 1.0, 1e-6);
  EXPECT_NEAR(pe.vs / 2393.568, 1.0, 1e-6);
  EXPECT_NEAR(pe.vp / 3908.680, 1.0, 1e-6);
}

TEST(CompositeStiffness, LatticeInversionMatchesHandValues) {
  // Plane stress: kn = E·t/(√3(1 − ν)) = 3.3e9/1.3856406 = 2.3815698e9 N/m, ks = kn(1 − 3ν)/(1 + ν) = kn/3.
  // Plane strain: kn = E·t/(√3(1 + ν)(1 − 2ν)) = 3.3e9/1.2470766 = 2.6461887e9 N/m, ks = kn(1 − 4ν) = 0.2·kn.
  const auto ps = mc::composite_stiffness(mc::wave_speeds(kE, kNu, kRho, mc::PlaneMode::plane_stress), kRho, kT);
  const auto pe = mc::composite_stiffness(mc::wave_speeds(kE, kNu, kRho, mc::PlaneMode::plane_strain), kRho, kT);
  EXPECT_NEAR(ps.kn / 2.3815698e9, 1.0, 1e-6);
  EXPECT_NEAR(ps.ks / (2.3815698e9 / 3.0), 1.0, 1e-6);
  EXPECT_NEAR(pe.kn / 2.6461887e9, 1.0, 1e-6);
  EXPECT_NEAR(pe.ks / (0.2 * 2.6461887e9), 1.0, 1e-6);
}

TEST(CompositeStiffness, NetworkElasticityInvertsIt) {
  // E·t = S·kn(kn + ks)/(3kn + ks), ν = (kn − ks)/(3kn + ks): round trip to round-off, any S.
  for (double S : {mc::kLatticeBondDensity, 4.15}) {
    const auto k = mc::composite_stiffness(mc::wave_speeds(kE, kNu, kRho, mc::PlaneMode::plane_stress), kRho, kT, S);
    const mc::SheetElasticity e = mc::network_elasticity(k.kn, k.ks, kT, S);
    EXPECT_NEAR(e.youngs_modulus / kE, 1.0, 1e-12);
    EXPECT_NEAR(e.poisson_ratio, kNu, 1e-12);
  }
  // Plane strain: the sheet shows E/(1 − ν²) and ν/(1 − ν); from_sheet brings back E and ν.
  const auto k = mc::composite_stiffness(mc::wave_speeds(kE, kNu, kRho, mc::PlaneMode::plane_strain), kRho, kT);
  const mc::SheetElasticity sheet = mc::network_elasticity(k.kn, k.ks, kT);
  EXPECT_NEAR(sheet.youngs_modulus / (kE / (1.0 - kNu * kNu)), 1.0, 1e-12);
  EXPECT_NEAR(sheet.poisson_ratio, kNu / (1.0 - kNu), 1e-12);
  const mc::SheetElasticity back = mc::from_sheet(sheet, mc::PlaneMode::plane_strain);
  EXPECT_NEAR(back.youngs_modulus / kE, 1.0, 1e-12);
  EXPECT_NEAR(back.poisson_ratio, kNu, 1e-12);
}

TEST(CompositeStiffness, BarWaveEqualsChainRelationWithoutShearSprings) {
  // Lattice of disc mass m, spacing d: ρ·t = m/(√3 d²/2). With ks = 0 the sheet modulus is
  // E·t = 2√3·kn/3, so the bar wave sqrt(E t/(ρ t)) = d·sqrt(kn/m), the 1D chain relation.
  const double kn = 2e9, m = 0.01, d = 0.01;
  const mc::SheetElasticity e = mc::network_elasticity(kn, 0.0, 1.0);
  const double rho_t = m / (std::sqrt(3.0) * d * d / 2.0);
  EXPECT_NEAR(std::sqrt(e.youngs_modulus / rho_t) / (d * std::sqrt(kn / m)), 1.0, 1e-12);
}

TEST(CompositeStiffness, RejectsPoissonRatioBeyondTheLattice) {
  // ν = 0.3 in plane strain is a sheet ν of 0.43 > 1/3: ks would be negative.
  EXPECT_THROW(mc::composite_stiffness(mc::wave_speeds(kE, 0.3, kRho, mc::PlaneMode::plane_strain), kRho, kT),
               std::invalid_argument);
  EXPECT_THROW(mc::wave_speeds(kE, 0.5, kRho, mc::PlaneMode::plane_stress), std::invalid_argument);
  EXPECT_THROW(mc::wave_speeds(-1.0, 0.2, kRho, mc::PlaneMode::plane_stress), std::invalid_argument);
}

TEST(MaterialFromElastic, SplitsThePoreShareAndScalesCohesion) {
  mc::ElasticInput in;
  in.youngs_modulus = kE;
  in.poisson_ratio = kNu;
  in.density = kRho;
  in.thickness = kT;
  in.mean_diameter = 0.0075;
  in.pore_share = 0.8;
  in.strain_limit = 1.5e-4;
  in.cohesion_ratio = 3.0;
  in.alpha = 1.5;
  std::string log;
  const mdem::solver::Material m = mc::material_from_elastic(in, &log);
  // Lattice (all pairs touch): S_eff = (w + (1 − w)/2)·2√3 = 0.9·2√3, so the total springs are
  // the lattice values / 0.9.
  const double kn = 2.3815698e9 / 0.9;
  EXPECT_NEAR(m.kn_pore / (0.8 * kn), 1.0, 1e-6);
  EXPECT_NEAR(m.kn_contact / (0.2 * kn), 1.0, 1e-6);
  EXPECT_NEAR(m.ks_pore / (0.8 * kn / 3.0), 1.0, 1e-6);
  EXPECT_NEAR(m.beta, 1.00015, 1e-15);
  // C = κ·k_n,p·(β − 1)·d
  EXPECT_NEAR(m.cohesion / (3.0 * 0.8 * kn * 1.5e-4 * 0.0075), 1.0, 1e-6);
  EXPECT_NEAR(mc::cohesion_ratio(m, 0.0075), 3.0, 1e-9);
  EXPECT_EQ(m.alpha, 1.5);
  EXPECT_NE(log.find("V_p = 3784.56"), std::string::npos) << log;
  // An explicit shear ratio replaces the wave-speed one.
  in.shear_ratio = 0.5;
  const mdem::solver::Material r = mc::material_from_elastic(in);
  EXPECT_NEAR(r.ks_pore / r.kn_pore, 0.5, 1e-12);
}

TEST(BondDensity, TriangularLatticeIsTwoRootThree) {
  // Every disc has 6 touching neighbours at d: 3 bonds of L² = d² per cell of √3d²/2, so
  // S = 2√3 for any α below √3; all of them touch. Interior window: edge effects excluded.
  const double d = 0.01;
  const mdem::solver::Assembly a = mdem::structures::triangular_block(40, 40, d, mdem::structures::BlockSupport::none);
  const double h = d * std::sqrt(3.0) / 2.0;
  // Window spanning whole lattice periods (d along x, 2h along z), starting between rows.
  const double x0 = 5 * d + 0.25 * d, z0 = 5 * h + 0.5 * h;
  const mc::BondDensity s = mc::bond_density(a, 0, 1.5, x0, z0, x0 + 20 * d, z0 + 20 * h);
  EXPECT_NEAR(s.bonds / mc::kLatticeBondDensity, 1.0, 0.05);
  EXPECT_NEAR(s.touching / s.bonds, 1.0, 1e-12);
}
