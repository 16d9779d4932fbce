// Damping against the damped oscillator: two discs on one pore-spring of stiffness k form an
// oscillator of natural frequency ω_n = sqrt(k/m_red). Mass-proportional damping tuned to ω_n
// (eq. 1–2: C = 2ζω_n·m) and the spring's own relative-velocity dashpot (2ζ·sqrt(m_red·k)) each
// give that mode the damping ratio ζ; the logarithmic decrement of the motion the integrator
// produces, δ = ln(A_n/A_{n+N})/N = 2πζ/sqrt(1 − ζ²), gives ζ back.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/simulation.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

constexpr double kR = 0.005, kKn = 1e7, kSpacing = 2.2 * kR;

// ζ measured from the peaks of the stretch over `cycles` periods.
double measured_ratio(solver::Model model, int cycles) {
  solver::Simulation sim(std::move(model));
  EXPECT_EQ(sim.bonds().size(), 1u);
  auto& d = const_cast<solver::Discs&>(sim.discs());
  d.kin[0].vx = -0.01;
  d.kin[1].vx = 0.01;
  std::vector<double> peaks;
  double before = 0.0, now = 0.0;
  while (peaks.size() < static_cast<std::size_t>(cycles + 1) && sim.steps() < 10'000'000) {
    EXPECT_TRUE(sim.step());
    const double next = d.kin[1].x - d.kin[0].x - kSpacing;
    if (sim.steps() > 2 && now > before && now >= next && now > 0.0) peaks.push_back(now);
    before = now;
    now = next;
  }
  EXPECT_EQ(peaks.size(), static_cast<std::size_t>(cycles + 1));
  const double delta = std::log(peaks.front() / peaks.back()) / cycles;
  return delta / std::sqrt(4.0 * std::acos(-1.0) * std::acos(-1.0) + delta * delta);
}

solver::Material spring_only() {
  solver::Material mat = fixtures::stiff_material(kKn, 0.0);
  mat.alpha = 1.2;
  mat.kn_contact = 0.0;
  return mat;
}

double natural_frequency(const solver::Material& mat) {
  const double m = mat.density * std::acos(-1.0) * kR * kR * 0.1;
  return std::sqrt(kKn / (0.5 * m));
}

}  // namespace

// The step is ω_nΔt = 0.02: the peaks are sampled within (0.02/2)²/2 = 5e-5 of their height and
// the scheme's damping differs from the continuous one by O((ωΔt)²) = 4e-4; 1% of ζ covers both.
TEST(Damping, MassProportionalDampingGivesTheModeItsRatio) {
  const solver::Material mat = spring_only();
  const double w = natural_frequency(mat), zeta = 0.05;
  solver::Model model = fixtures::two_discs(kR, kSpacing, mat, mat, true);
  model.settings.damping_ratio = zeta;
  model.settings.damping_frequency = w / (2.0 * std::acos(-1.0));
  model.settings.dt = 0.02 / w;
  EXPECT_NEAR(measured_ratio(std::move(model), 10) / zeta, 1.0, 0.01);
}

TEST(Damping, SpringDashpotGivesTwoDiscsItsRatio) {
  solver::Material mat = spring_only();
  const double w = natural_frequency(mat), zeta = 0.05;
  mat.dashpot_ratio = zeta;
  solver::Model model = fixtures::two_discs(kR, kSpacing, mat, mat, true);
  model.settings.dt = 0.02 / w;
  EXPECT_NEAR(measured_ratio(std::move(model), 10) / zeta, 1.0, 0.01);
}

// Without either, the same oscillator keeps its amplitude: velocity Verlet has no numerical
// damping (the peaks of 10 periods agree to the sampling error, 5e-5).
TEST(Damping, UndampedOscillatorKeepsItsAmplitude) {
  const solver::Material mat = spring_only();
  solver::Model model = fixtures::two_discs(kR, kSpacing, mat, mat, true);
  model.settings.dt = 0.02 / natural_frequency(mat);
  EXPECT_NEAR(measured_ratio(std::move(model), 10), 0.0, 1e-5);
}
