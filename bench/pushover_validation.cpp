// Benchmark: DEM pushover of a cantilever RC pier against plane-section analysis (issue 14,
// docs/validation.md). Four cases, longitudinal ratio 0.5 % and 2 % × axial load ratio 0.05 and
// 0.2, built from scenarios/validation/pier-pushover.yaml (only the bars and the actuator's axial
// load change). For each: the axial force the base carries once gravity has settled, the peak of
// the quasi-static part of the force–drift curve (until the kinetic energy first exceeds 1 kJ:
// after that the force is an impact, not a resistance), and M_n / H from validation/ with that
// axial force (H: the height of the cap's centre of mass, where the actuator acts). CSV on stdout.
//
//   mdem_bench_pushover_validation [--size 100] [--speed 20] [--cases 4] [--threads 1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "app/scenario.hpp"
#include "solver/simulation.hpp"
#include "validation/section_analysis.hpp"

using namespace mdem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) {
    std::fprintf(stderr, "scenario template: `%s` not found\n", from.c_str());
    std::exit(2);
  }
  text.replace(at, from.size(), to);
}

}  // namespace

int main(int argc, char** argv) {
  double size_mm = 100.0, speed_mm = 20.0;
  int cases = 4, threads = 1;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--size")) size_mm = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--speed")) speed_mm = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--cases")) cases = std::atoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--threads")) threads = std::atoi(argv[k + 1]);
    else {
      std::fprintf(stderr, "usage: %s [--size MM] [--speed MM_PER_S] [--cases 1..4] [--threads N]\n", argv[0]);
      return 2;
    }
  }
  const std::string dir = std::string(MDEM_SOURCE_DIR) + "/scenarios/validation/";
  const std::string base = read_text(dir + "pier-pushover.yaml");
  const double fc = 30.43e6, b = 0.5, h = 1.0, cover = 0.075, weight_to_base = 81e3;  // measured: deck + pier above the base
  std::printf("rho_pct,axial_ratio,size_mm,speed_mm_s,discs,N_kN,H_m,peak_kN,peak_drift_pct,quasi_static_until_pct,"
              "Mn_kNm,Vn_kN,ratio,wall_s\n");
  int done = 0;
  for (const double rho : {0.005, 0.02})
    for (const double n : {0.05, 0.2}) {
      if (done++ >= cases) break;
      const double per_layer = 0.5 * rho * b * h, bar = rho < 0.01 ? 0.020 : 0.025;
      const double count = per_layer / (0.25 * std::numbers::pi * bar * bar);
      const double axial = n * fc * b * h - weight_to_base;
      std::string text = base;
      char bars[96], load[160], packing[64];
      std::snprintf(bars, sizeof bars, "bar_diameter: %.0f mm, bars_per_layer: %.4f", bar * 1e3, count);
      replace(text, "bar_diameter: 20 mm, bars_per_layer: 3.979", bars);
      std::snprintf(load, sizeof load, "pushover: {axial_load: %.1f kN, speed: %.4g mm/s, drift: 3 %%, start: 0.3 s}",
                    axial / 1e3, speed_mm);
      replace(text, "pushover: {axial_load: 677 kN, speed: 20 mm/s, drift: 3 %, start: 0.3 s}", load);
      std::snprintf(packing, sizeof packing, "packing: {diameter: %.4g mm}", size_mm);
      replace(text, "packing: {diameter: 100 mm}", packing);
      const double push_time = 0.03 * 2.9 / (speed_mm * 1e-3);
      replace(text, "duration: 4.8 s", "duration: " + std::to_string(0.3 + push_time) + " s");
      app::Scenario sc = app::load_scenario_text(text, dir + "pier-pushover.yaml");
      sc.model.settings.threads = threads;
      solver::Simulation sim(std::move(sc.model));
      const auto t0 = std::chrono::steady_clock::now();
      const double height = sim.actuator_height();  // the cap's centre of mass, where the actuator acts
      double base_n = 0.0, peak = 0.0, peak_drift = 0.0, until = 0.0;
      bool quasi_static = true;
      const auto every = static_cast<int64_t>(std::max(1.0, 2e-3 / sim.dt()));
      while (sim.time() < sim.model().settings.duration && sim.step()) {
        if (sim.steps() % every != 0) continue;
        const solver::Observables o = sim.observe();
        if (sim.time() < 0.29) base_n = o.base_vertical;
        if (sim.time() < 0.3 || !quasi_static) continue;
        if (o.kinetic_energy > 1000.0) { quasi_static = false; continue; }
        until = o.actuator_displacement / height;
        if (o.actuator_force > peak) { peak = o.actuator_force; peak_drift = until; }
      }
      validation::RectSection section{h, b, {{cover, per_layer}, {h - cover, per_layer}}};
      validation::Concrete concrete;
      concrete.fc = fc;
      const validation::SectionPoint mn = validation::nominal_strength(section, concrete, validation::SteelGrade{}, base_n);
      const double vn = mn.moment / height;
      std::printf("%.2f,%.2f,%.4g,%.4g,%zu,%.1f,%.4f,%.1f,%.3f,%.3f,%.1f,%.1f,%.3f,%.1f\n", rho * 100, n, size_mm, speed_mm,
                  sim.discs().size(), base_n / 1e3, height, peak / 1e3, peak_drift * 100, until * 100, mn.moment / 1e3,
                  vn / 1e3, peak / vn, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::fflush(stdout);
    }
  return 0;
}
