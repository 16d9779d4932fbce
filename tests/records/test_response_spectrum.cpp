// Elastic response spectra: resonance of a long sine, rigid limit, cross-check with Newmark.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mdem/input_error.hpp"
#include "record_files.hpp"
#include "records/generators.hpp"
#include "records/readers.hpp"
#include "records/response_spectrum.hpp"
#include "records/scaling.hpp"

using namespace mdem::records;
using mdem::records::testing::bundled;
using std::numbers::pi;

// Steady state of ü + 2ζωu̇ + ω²u = −A sin Ωt: PSA = A / sqrt((1 − β²)² + (2ζβ)²),
// β = Ω/ω, largest at β² = 1 − 2ζ² (T = 0.9975·Tp for ζ = 0.05), where it is
// A/(2ζ sqrt(1 − ζ²)) = 10.0125·A. After 30 cycles the transient has decayed by
// exp(−ζω·30Tp) ≈ 8e-5. The grid step is 0.2% of Tp, so the peak must lie within 1%
// of Tp; its height within 1% (sampling at Tp/100 shaves ≈ (π/100)²/8 ≈ 1e-4 off A).
TEST(ResponseSpectrum, LongSinePeaksAtItsPeriod) {
  const double A = 1.0, Tp = 0.5;
  SineSpec s;
  s.amplitude = A;
  s.period = Tp;
  s.cycles = 30;
  s.dt = Tp / 100;
  const TimeSeries acc = make_sine(s);
  std::vector<double> periods;
  for (double T = 0.5 * Tp; T <= 2.0 * Tp + 1e-12; T += 0.002 * Tp) periods.push_back(T);
  const ResponseSpectrum rs = response_spectrum(acc, periods, 0.05);
  const auto peak = std::max_element(rs.psa.begin(), rs.psa.end()) - rs.psa.begin();
  EXPECT_NEAR(rs.period[std::size_t(peak)] / Tp, 1.0, 0.01);
  EXPECT_NEAR(rs.psa[std::size_t(peak)] / A, 1.0 / (2 * 0.05 * std::sqrt(1 - 0.05 * 0.05)), 0.1);
  // Away from resonance the static-like and isolated ends are far lower.
  EXPECT_LT(rs.psa.front(), 0.3 * rs.psa[std::size_t(peak)]);
  EXPECT_LT(rs.psa.back(), 0.3 * rs.psa[std::size_t(peak)]);
}

// Rigid limit: T = 0 is the PGA by definition (exact); at T = 5 ms the oscillator
// (200 Hz) follows a record low-passed at 15 Hz quasi-statically, PSA/PGA − 1 ~
// (15/200)² ≈ 0.6%, so within 1%.
TEST(ResponseSpectrum, ShortPeriodsTendToPga) {
  const Record r = read_peer_at2(bundled("ElCentro1940_IELC180.AT2"));
  const std::vector<double> periods{0.0, 0.005};
  const ResponseSpectrum rs = response_spectrum(r.acceleration, periods);
  const double pga = peak_abs(r.acceleration);
  EXPECT_EQ(rs.psa[0], pga);
  EXPECT_NEAR(rs.psa[1] / pga, 1.0, 0.01);
}

// Newmark average acceleration with 100 substeps per record step (linear input between
// samples, so both solve the same problem): its period error (ωh)²/12 is below 4e-6
// at T = 0.1 s. response_spectrum() reads peaks at T/100 substeps, under-reading them
// by at most 1 − cos(π/100) ≈ 5e-4; 1e-3 covers both.
TEST(ResponseSpectrum, AgreesWithFineNewmarkOnElCentro) {
  const Record r = read_peer_at2(bundled("ElCentro1940_IELC180.AT2"));
  const std::vector<double> periods{0.1, 0.3, 1.0, 3.0};
  const double zeta = 0.05;
  const ResponseSpectrum rs = response_spectrum(r.acceleration, periods, zeta);
  const auto& ag = r.acceleration.values;
  for (std::size_t p = 0; p < periods.size(); ++p) {
    const double w = 2 * pi / periods[p];
    const int sub = 100;
    const double h = r.dt / sub;
    // Newmark γ = 1/2, β = 1/4 in incremental form for m = 1.
    const double keff = w * w + 2 * zeta * w * 2 / h + 4 / (h * h);
    double u = 0, v = 0, a = -ag[0], peak = 0;
    for (std::size_t k = 0; k + 1 < ag.size(); ++k) {
      for (int j = 1; j <= sub; ++j) {
        const double p1 = -(ag[k] + (ag[k + 1] - ag[k]) * j / double(sub));
        const double rhs = p1 + 4 / (h * h) * u + 4 / h * v + a + 2 * zeta * w * (2 / h * u + v);
        const double un = rhs / keff;
        const double vn = 2 / h * (un - u) - v;
        a = 4 / (h * h) * (un - u) - 4 / h * v - a;
        u = un;
        v = vn;
        peak = std::max(peak, std::abs(u));
      }
    }
    // Free vibration after the end, one period, as response_spectrum() does.
    const int free_steps = int(std::ceil(periods[p] / h));
    for (int j = 0; j < free_steps; ++j) {
      const double rhs = 4 / (h * h) * u + 4 / h * v + a + 2 * zeta * w * (2 / h * u + v);
      const double un = rhs / keff;
      const double vn = 2 / h * (un - u) - v;
      a = 4 / (h * h) * (un - u) - 4 / h * v - a;
      u = un;
      v = vn;
      peak = std::max(peak, std::abs(u));
    }
    EXPECT_NEAR(rs.sd[p] / peak, 1.0, 1e-3) << "T = " << periods[p];
    EXPECT_NEAR(rs.psa[p], w * w * rs.sd[p], 1e-12 * rs.psa[p]);
  }
}

TEST(ResponseSpectrum, RejectsBadDampingAndPeriods) {
  const TimeSeries acc{0, 0.01, {0, 1, 0}, TimeSeries::AfterEnd::zero};
  const std::vector<double> ok{0.5}, bad{-0.1};
  EXPECT_THROW(response_spectrum(acc, ok, 1.0), mdem::InputError);
  EXPECT_THROW(response_spectrum(acc, bad), mdem::InputError);
}
