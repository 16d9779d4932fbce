// Plane-section analysis of rectangular RC sections against hand calculations (EC2 §3.1.7).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "validation/section_analysis.hpp"

using namespace mdem::validation;

namespace {

// The project's validation sections: h = 1.0 m in the bending direction, b = 0.5 m, two equal
// layers 0.075 m from each face, C30 (f_c = 30.43 MPa), B500B.
constexpr double kH = 1.0, kB = 0.5, kCover = 0.075, kFc = 30.43e6;

RectSection symmetric_section(double rho) {
  const double layer = 0.5 * rho * kB * kH;
  return RectSection{kH, kB, {{kCover, layer}, {kH - kCover, layer}}};
}

Concrete c30(ConcreteBlock block = ConcreteBlock::parabola_rectangle) {
  Concrete c;
  c.fc = kFc;
  c.block = block;
  return c;
}

// The section's axial force and moment by midpoint strips, from the stress laws alone: an
// integration independent of the library's.
struct StripResult {
  double axial, moment;
};
StripResult concrete_strips(const Concrete& c, double width, double depth, double top, double phi, int n) {
  StripResult r{0, 0};
  const double dy = depth / n;
  for (int k = 0; k < n; ++k) {
    const double y = (k + 0.5) * dy;
    const double f = width * dy * c.stress(top - phi * y);
    r.axial += f;
    r.moment += f * (0.5 * depth - y);
  }
  return r;
}
StripResult strips(const RectSection& s, const Concrete& c, const SteelGrade& st, double top, double phi, int n) {
  StripResult r = concrete_strips(c, s.width, s.depth, top, phi, n);
  for (const BarLayer& b : s.bars) {
    const double f = b.area * st.stress(top - phi * b.depth);
    r.axial += f;
    r.moment += f * (0.5 * s.depth - b.depth);
  }
  return r;
}

}  // namespace

TEST(SteelGrade, BilinearWithHardeningOddAndZeroBeyondRupture) {
  const SteelGrade s;
  const double eps_y = s.fy / s.E, fu = s.fu_over_fy * s.fy;
  // Exact breakpoints of a piecewise-linear law: only rounding, hence 1e-12 relative.
  EXPECT_NEAR(s.stress(eps_y) / s.fy, 1.0, 1e-12);
  EXPECT_NEAR(s.stress(s.eps_u) / fu, 1.0, 1e-12);
  EXPECT_NEAR(s.stress(0.5 * eps_y) / (0.5 * s.fy), 1.0, 1e-12);
  EXPECT_NEAR(s.stress(0.5 * (eps_y + s.eps_u)) / (0.5 * (s.fy + fu)), 1.0, 1e-12);
  for (const double e : {1e-4, eps_y, 0.01, 0.03, s.eps_u}) EXPECT_EQ(s.stress(-e), -s.stress(e)) << e;
  EXPECT_EQ(s.stress(0.0), 0.0);
  EXPECT_EQ(s.stress(1.0001 * s.eps_u), 0.0);
  EXPECT_EQ(s.stress(-1.0001 * s.eps_u), 0.0);
}

TEST(Concrete, ParabolaRectangleAndRectangularLaws) {
  const Concrete pr = c30();
  // eq. 3.17 at ε_c2/2: f_c·(1 − 0.5²) = 0.75 f_c; eq. 3.18 from ε_c2 on. Rounding only.
  EXPECT_NEAR(pr.stress(0.5 * pr.eps_c2) / kFc, 0.75, 1e-12);
  EXPECT_NEAR(pr.stress(pr.eps_c2) / kFc, 1.0, 1e-12);
  EXPECT_NEAR(pr.stress(pr.eps_cu2) / kFc, 1.0, 1e-12);
  EXPECT_EQ(pr.stress(-1e-4), 0.0);  // no tensile strength
  EXPECT_EQ(pr.stress(0.0), 0.0);
  const Concrete rect = c30(ConcreteBlock::rectangular);
  // λ = 0.8: the block ends where the strain is 0.2·ε_cu2 = 0.7‰.
  EXPECT_EQ(rect.stress(0.99 * 0.0007), 0.0);
  EXPECT_EQ(rect.stress(1.01 * 0.0007), kFc);
  EXPECT_EQ(rect.stress(-1e-4), 0.0);
}

// Parabola–rectangle (n = 2, ε_c2 = 2‰, ε_cu2 = 3.5‰) at ε_cu2: α = 17/21, β = 99/238. Below ε_c2
// (ε in ‰): α = ε(6 − ε)/12, β = (8 − ε)/(4(6 − ε)). The block integration is exact there (σ is
// quadratic in y on each piece, 8-point Gauss–Legendre integrates σ·y exactly), so only rounding
// remains: 1e-12, far inside the 1e-4 of the tabulated three-digit values.
TEST(ConcreteForce, StressBlockFactorsMatchEC2) {
  const Concrete c = c30();
  const double b = 0.5, h = 1.0;
  for (const double x : {0.1, 0.3, 0.9}) {
    const ConcreteForce f = concrete_force(c, b, h, c.eps_cu2, c.eps_cu2 / x);
    EXPECT_NEAR(f.force / (kFc * b * x), 17.0 / 21.0, 1e-12) << "x = " << x;
    EXPECT_NEAR(f.centroid_depth / x, 99.0 / 238.0, 1e-12) << "x = " << x;
  }
  const double e = 1.2;  // ‰
  const ConcreteForce f = concrete_force(c, b, h, e * 1e-3, e * 1e-3 / 0.4);
  EXPECT_NEAR(f.force / (kFc * b * 0.4), e * (6 - e) / 12, 1e-12);
  EXPECT_NEAR(f.centroid_depth / 0.4, (8 - e) / (4 * (6 - e)), 1e-12);
  // The rectangular block at ε_cu2: η·f_c over λx, α = 0.8, β = 0.4; exact (constant stress).
  const ConcreteForce r = concrete_force(c30(ConcreteBlock::rectangular), b, h, c.eps_cu2, c.eps_cu2 / 0.3);
  EXPECT_NEAR(r.force / (kFc * b * 0.3), 0.8, 1e-12);
  EXPECT_NEAR(r.centroid_depth / 0.3, 0.4, 1e-12);
}

// A compression zone deeper than the section and a nearly uniform strain (φh = 1e-9 of the top
// strain): the cut at h and the absence of a 1/φ² cancellation. Against 10⁵ midpoint strips
// (smooth integrand, error ~ σ''h²/24·(h/n)², far below 1e-9 relative).
TEST(ConcreteForce, WholeSectionCompressedAndNearlyUniform) {
  const Concrete c = c30();
  const double b = 0.5, h = 1.0, top = 0.0015;
  for (const double phi : {1e-3, 1e-12}) {
    const ConcreteForce f = concrete_force(c, b, h, top, phi);
    const StripResult ref = concrete_strips(c, b, h, top, phi, 100000);
    EXPECT_NEAR(f.force / ref.axial, 1.0, 1e-9) << "phi = " << phi;
    EXPECT_NEAR(f.force * (h / 2 - f.centroid_depth), ref.moment, 1e-9 * ref.axial * h) << "phi = " << phi;
  }
}

// Singly reinforced section, EC2 rectangular block (λ = 0.8, η = 1), elastic–perfectly plastic steel,
// N = 0. Equilibrium η·f_c·b·λx = A_s·f_y gives the block depth a = λx = A_s·f_y/(η·f_c·b) and
// M_n = A_s·f_y·(d − a/2). Once the bar has yielded and the block lies in the section the moment is
// this on the whole plateau (the block's depth is fixed by A_s·f_y), and the block's integral is exact
// with the equilibrium solved to rounding: 1e-9 relative, well inside the 0.5% asked for.
TEST(SectionAnalysis, SinglyReinforcedRectangularBlockMatchesClosedForm) {
  const double h = 0.5, b = 0.3, d = 0.45, As = 3 * 201.06e-6;  // 3 φ16, ρ = 0.45%
  const RectSection s{h, b, {{d, As}}};
  Concrete c;
  c.fc = 30e6;
  c.block = ConcreteBlock::rectangular;
  SteelGrade st;
  st.fu_over_fy = 1.0;
  const double a = As * st.fy / (c.fc * b);
  const double x = a / 0.8;
  const double eps_s = c.eps_cu2 * (d - x) / x;
  ASSERT_GT(eps_s, st.fy / st.E) << "the closed form needs the bar yielded";
  ASSERT_LT(eps_s, st.eps_u) << "and not ruptured";
  const double Mn = As * st.fy * (d - a / 2);
  const SectionPoint p = nominal_strength(s, c, st, 0.0);
  EXPECT_NEAR(p.moment / Mn, 1.0, 1e-9);
  const SectionPoint u = section_at_top_strain(s, c, st, 0.0, c.eps_cu2);
  EXPECT_NEAR(u.neutral_axis / x, 1.0, 1e-9);
  EXPECT_NEAR(u.moment / Mn, 1.0, 1e-9);
}

// The docs' hand calculation (docs/validation.md, ρ = 0.5%, N = 0.05·f_c·b·h, rectangular block,
// B500B with its hardening) at ε_cu2: with the compression bars elastic and the tension bars
// hardening, axial equilibrium is a quadratic in x,
//   η f_c b λ x² + [A₂ E ε_cu − A₁ (f_y − E_h ε_y) + A₁ E_h ε_cu − N] x − (A₂ E ε_cu d' + A₁ E_h ε_cu d) = 0.
// The library solves the same equations numerically to rounding: 1e-9 relative.
TEST(SectionAnalysis, TwoLayersAtUltimateStrainMatchTheDocsHandCalculation) {
  const RectSection s = symmetric_section(0.005);
  const Concrete c = c30(ConcreteBlock::rectangular);
  const SteelGrade st;
  const double N = 0.05 * kFc * kB * kH;
  const double A1 = s.bars[1].area, A2 = s.bars[0].area, d = s.bars[1].depth, dp = s.bars[0].depth;
  const double ecu = c.eps_cu2, ey = st.fy / st.E, Eh = (st.fu_over_fy - 1) * st.fy / (st.eps_u - ey);
  const double qa = kFc * kB * 0.8;
  const double qb = A2 * st.E * ecu - A1 * (st.fy - Eh * ey) + A1 * Eh * ecu - N;
  const double qc = -(A2 * st.E * ecu * dp + A1 * Eh * ecu * d);
  const double x = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  const double e2 = ecu * (x - dp) / x, e1 = ecu * (d - x) / x;
  ASSERT_GT(e2, 0);
  ASSERT_LT(e2, ey) << "compression bars assumed elastic";
  ASSERT_GT(e1, ey) << "tension bars assumed hardening";
  ASSERT_LT(e1, st.eps_u);
  const double C = qa * x, F2 = A2 * st.E * e2, T = A1 * (st.fy + Eh * (e1 - ey));
  const double M = C * (kH / 2 - 0.4 * x) + F2 * (kH / 2 - dp) + T * (d - kH / 2);
  const SectionPoint p = section_at_top_strain(s, c, st, N, ecu);
  EXPECT_NEAR(p.neutral_axis / x, 1.0, 1e-9);
  EXPECT_NEAR(p.moment / M, 1.0, 1e-9);
  std::printf("hand calculation (rectangular block at eps_cu2): x = %.5f m, eps_s2 = %.6f, eps_s1 = %.6f, "
              "C = %.2f kN, F2 = %.2f kN, T = %.2f kN, M = %.2f kN m\n",
              x, e2, e1, C / 1e3, F2 / 1e3, T / 1e3, M / 1e3);
}

// At the points nominal_strength returns, the section's axial force is N: the library's own sum
// (bisection to rounding) and 40 000 midpoint strips of the stress laws. The strip error is at most
// ~|Δσ'|·Δy²/8 per kink plus σ''·h·Δy²/24, a few newtons; 1e-6 of f_c·b·h (15 N) bounds both.
// The scale is f_c·b·h, not N, so that N = 0 has one too.
TEST(SectionAnalysis, AxialEquilibriumAtTheNominalStrength) {
  const SteelGrade st;
  for (const ConcreteBlock block : {ConcreteBlock::parabola_rectangle, ConcreteBlock::rectangular}) {
    const Concrete c = c30(block);
    for (const double rho : {0.005, 0.02}) {
      const RectSection s = symmetric_section(rho);
      for (const double nu : {0.0, 0.2}) {
        const double N = nu * kFc * kB * kH, scale = kFc * kB * kH;
        const SectionPoint p = nominal_strength(s, c, st, N);
        EXPECT_NEAR(p.axial, N, 1e-6 * scale) << "rho " << rho << " nu " << nu;
        if (block == ConcreteBlock::parabola_rectangle) {
          // The strips' step at the rectangular block's edge would cost O(Δy): not this check.
          const StripResult r = strips(s, c, st, p.top_strain, p.curvature, 40000);
          EXPECT_NEAR(r.axial, N, 1e-6 * scale) << "rho " << rho << " nu " << nu;
          EXPECT_NEAR(r.moment, p.moment, 1e-6 * scale * kH) << "rho " << rho << " nu " << nu;
        }
      }
    }
  }
}

// The curve: its points, in order, end at the limit, and none exceeds M_n (which is refined
// between samples, so by at most rounding).
TEST(SectionAnalysis, MomentCurvatureCurveEndsAtTheLimitAndPeaksAtNominalStrength) {
  const RectSection s = symmetric_section(0.02);
  const Concrete c = c30();
  const SteelGrade st;
  const double N = 0.2 * kFc * kB * kH;
  const std::vector<SectionPoint> curve = moment_curvature(s, c, st, N, 50);
  ASSERT_EQ(curve.size(), 50u);
  EXPECT_EQ(curve.back().top_strain, c.eps_cu2);  // concrete crushing governs here
  EXPECT_LT(curve.front().curvature, 1e-9);       // starts (nearly) uniform: N carried at φ ≈ 0
  const SectionPoint peak = nominal_strength(s, c, st, N);
  for (std::size_t k = 1; k < curve.size(); ++k) {
    EXPECT_GT(curve[k].top_strain, curve[k - 1].top_strain);
    EXPECT_GT(curve[k].curvature, curve[k - 1].curvature);
    EXPECT_LE(curve[k].moment, peak.moment * (1 + 1e-12));
  }
  EXPECT_THROW(moment_curvature(s, c, st, N, 1), std::invalid_argument);
}

// A very lightly reinforced section (ρ = 0.02%, N = 0): the bar reaches eps_u long before the top
// fibre reaches eps_cu2 (hand estimate: x ≈ A_s f_u/(0.81 f_c b) ≈ 4 mm, ε_s ≈ ε_cu2·d/x ≈ 0.8).
// The curve then stops where the bar is at eps_u (the top strain found by bisection to rounding).
TEST(SectionAnalysis, BarRuptureEndsTheCurveBeforeCrushing) {
  const RectSection s{kH, kB, {{kH - kCover, 1e-4}}};
  const Concrete c = c30();
  const SteelGrade st;
  const std::vector<SectionPoint> curve = moment_curvature(s, c, st, 0.0, 20);
  EXPECT_LT(curve.back().top_strain, c.eps_cu2);
  EXPECT_NEAR(curve.back().max_steel_strain / st.eps_u, 1.0, 1e-9);
  const SectionPoint p = nominal_strength(s, c, st, 0.0);
  EXPECT_LE(p.max_steel_strain, st.eps_u);
  // The bar carries at most f_u: M_n ≤ A_s f_u d (lever at most d).
  EXPECT_LE(p.moment, 1e-4 * st.fu_over_fy * st.fy * (kH - kCover));
}

TEST(SectionAnalysis, RejectsTensionAndLoadsBeyondSquash) {
  const RectSection s = symmetric_section(0.01);
  const Concrete c = c30();
  const SteelGrade st;
  EXPECT_THROW(nominal_strength(s, c, st, -1.0), std::invalid_argument);
  EXPECT_THROW(nominal_strength(s, c, st, 1.1 * (kFc * kB * kH + 0.01 * kB * kH * 1.08 * st.fy)), std::invalid_argument);
  EXPECT_THROW(section_at_top_strain(s, c, st, 0.0, 0.004), std::invalid_argument);
  // 0.3 f_c b h needs a top strain above 1e-4 even uncurved.
  EXPECT_THROW(section_at_top_strain(s, c, st, 0.3 * kFc * kB * kH, 1e-4), std::domain_error);
}

// The four cases the DEM pushover is validated against (docs/validation.md): ρ = 0.5% and 2%,
// N/(f_c b h) = 0.05 and 0.2, cantilever L = 3.0 m, V_n = M_n/L. Printed for the docs; asserted only
// what a correct analysis must show. Below the balanced load (hand estimate: x_b = d·ε_cu2/(ε_cu2 + ε_y)
// = 0.54 m, N_b ≈ 0.81 f_c b x_b ≈ 0.44 f_c b h) the tension bars yield at M_n and M_n grows with N;
// it grows with ρ; and it lies between N(h/2 − x) + A₁f_y(d − x) (tension bars at least at f_y, all
// compression above the neutral axis x, the top bars in it) and N·h/2 + A₁f_u·d (the compression,
// N + the tension, at most h/2 above mid-depth; the tension bars at most at f_u).
TEST(SectionAnalysis, ValidationCasesBehaveAsTheyMust) {
  const SteelGrade st;
  const double L = 3.0;
  std::printf("%-18s %6s %5s %12s %9s %11s %11s %10s\n", "block", "rho", "N/fcbh", "M_n [kN m]", "x [m]",
              "top strain", "steel eps", "V_n [kN]");
  for (const ConcreteBlock block : {ConcreteBlock::parabola_rectangle, ConcreteBlock::rectangular}) {
    const Concrete c = c30(block);
    double Mn[2][2];
    for (int i = 0; i < 2; ++i) {
      const double rho = i == 0 ? 0.005 : 0.02;
      const RectSection s = symmetric_section(rho);
      const double A1 = s.bars[1].area, d = s.bars[1].depth, dp = s.bars[0].depth;
      for (int j = 0; j < 2; ++j) {
        const double nu = j == 0 ? 0.05 : 0.2, N = nu * kFc * kB * kH;
        const SectionPoint p = nominal_strength(s, c, st, N);
        Mn[i][j] = p.moment;
        std::printf("%-18s %5.1f%% %5.2f %12.1f %9.4f %11.6f %11.6f %10.1f\n",
                    block == ConcreteBlock::rectangular ? "rectangular" : "parabola-rectangle", rho * 100, nu,
                    p.moment / 1e3, p.neutral_axis, p.top_strain, p.max_steel_strain, p.moment / L / 1e3);
        EXPECT_GT(p.max_steel_strain, st.fy / st.E) << "tension bars yield below the balanced load";
        ASSERT_GT(p.neutral_axis, dp) << "the bounds below assume compressed top bars";
        const double lower = N * (kH / 2 - p.neutral_axis) + A1 * st.fy * (d - p.neutral_axis);
        const double upper = N * kH / 2 + A1 * st.fu_over_fy * st.fy * d;
        EXPECT_GT(p.moment, lower) << "rho " << rho << " nu " << nu;
        EXPECT_LT(p.moment, upper) << "rho " << rho << " nu " << nu;
      }
    }
    for (int j = 0; j < 2; ++j) EXPECT_GT(Mn[1][j], Mn[0][j]) << "M_n grows with rho";
    for (int i = 0; i < 2; ++i) EXPECT_GT(Mn[i][1], Mn[i][0]) << "M_n grows with N below the balanced load";
  }
}
