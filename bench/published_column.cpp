// Benchmark: a published RC column test against the DEM (issue 14 item 5, docs/validation.md
// "A published column test"). Tanaka & Park (1990) Unit 5, PEER Structural Performance Database
// rectangular test 22: scenarios/validation/tanaka-park-1990-unit5.yaml is run by `mdem run`
// (a monotonic pushover), its force–drift curve is read from run.h5 (/series/actuator_force,
// /series/actuator_displacement, /meta actuator_height) and compared with the envelope of the
// measured cyclic history (bench/data/tanaka-park-1990-unit5.csv).
//
//   mdem_bench_published_column [--out DIR] [--size MM] [--speed MM_PER_S] [--seed S] [--threads N]
//                               [--mdem PATH] [--run RUN.h5]
//
// --run analyses an existing run.h5 instead of running the scenario; --size overrides the
// scenario's packing diameter (50 mm), --speed its pushover speed (10 mm/s; the duration follows),
// --seed its packing seed (1). Writes DIR/published_column.csv (one row per drift point: the
// measured envelope in each direction, their mean and the DEM's force), DIR/summary.csv (peak
// forces, drifts at 20% strength loss, the tolerances, section analysis) and
// DIR/published_column.png/.svg (measured history and envelope with the DEM's curve). The
// summary is also printed.
//
// Envelope: of a cyclic history, in each direction, the points that go beyond every earlier
// displacement in that direction (the first excursion to each new amplitude); the DEM's monotonic
// curve is put through the same function, after a centred moving average over 0.1 s of the
// series (the actuator's spring–dashpot force carries the discs' vibration), up to the first
// sample whose kinetic energy exceeds 1 kJ (the column collapsing). Peak: the largest force of an
// envelope. Drift at 20% strength loss: the first drift past the peak where the envelope falls
// below 0.8 × peak (linear interpolation), or the DEM's collapse if that comes first; "not
// reached" when the envelope stays above it up to its last point.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "reports/plots.hpp"
#include "reports/run_file.hpp"
#include "validation/section_analysis.hpp"

namespace fs = std::filesystem;
using namespace mdem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The test (PEER SPD rectangular test 22; docs/validation.md gives the sources).
constexpr double kShearSpan = 1.650;      // L [m], base to the lateral load
constexpr double kAxialLoad = 968e3;      // P [N], 0.10 f'c A_g
constexpr double kDepth = 0.550, kWidth = 0.550;
constexpr double kBarArea = 0.25 * std::numbers::pi * 0.020 * 0.020;  // D20 [m²]
constexpr double kCoverToAxis = 0.040 + 0.012 + 0.010;  // clear cover + R12 tie + half bar [m]

struct Curve {
  std::vector<double> drift, force;  // drift [-], force [N], positive in the direction of travel
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read\n", path.c_str());
    std::exit(2);
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial);
    out << text;
    if (!out) {
      std::fprintf(stderr, "%s: cannot write\n", partial.c_str());
      std::exit(1);
    }
  }
  fs::rename(partial, path);
}

// The measured history: "disp_mm,force_kN" rows after '#' comments and the header.
void read_measured(const std::string& path, std::vector<double>& disp, std::vector<double>& force) {
  std::istringstream in(read_text(path));
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    double d = 0, f = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &d, &f) != 2) {
      std::fprintf(stderr, "%s: bad row `%s`\n", path.c_str(), line.c_str());
      std::exit(2);
    }
    disp.push_back(d * 1e-3);
    force.push_back(f * 1e3);
  }
}

// The envelope in direction `sign` (+1 or −1) of a displacement history over height `height`.
Curve envelope(const std::vector<double>& disp, const std::vector<double>& force, double height, double sign) {
  Curve c;
  double reached = 0.0;
  for (std::size_t k = 0; k < disp.size(); ++k)
    if (sign * disp[k] > reached) {
      reached = sign * disp[k];
      c.drift.push_back(reached / height);
      c.force.push_back(sign * force[k]);
    }
  return c;
}

// Linear interpolation of a curve at drift x; NaN outside its range.
double at(const Curve& c, double x) {
  if (c.drift.empty() || x < c.drift.front() || x > c.drift.back()) return kNaN;
  const auto hi = std::lower_bound(c.drift.begin(), c.drift.end(), x);
  const auto k = static_cast<std::size_t>(hi - c.drift.begin());
  if (k == 0) return c.force[0];
  const double t = (x - c.drift[k - 1]) / (c.drift[k] - c.drift[k - 1]);
  return c.force[k - 1] + t * (c.force[k] - c.force[k - 1]);
}

struct Strength {
  double peak = 0.0, peak_drift = 0.0;
  double loss_drift = kNaN;  // drift at 20% strength loss; NaN: not reached
  double last_drift = 0.0;   // the curve's last drift
};

Strength strength(const Curve& c) {
  Strength s;
  std::size_t ip = 0;
  for (std::size_t k = 0; k < c.force.size(); ++k)
    if (c.force[k] > s.peak) {
      s.peak = c.force[k];
      s.peak_drift = c.drift[k];
      ip = k;
    }
  s.last_drift = c.drift.empty() ? 0.0 : c.drift.back();
  for (std::size_t k = ip + 1; k < c.force.size(); ++k)
    if (c.force[k] < 0.8 * s.peak) {
      const double t = (0.8 * s.peak - c.force[k - 1]) / (c.force[k] - c.force[k - 1]);
      s.loss_drift = c.drift[k - 1] + t * (c.drift[k] - c.drift[k - 1]);
      break;
    }
  return s;
}

// M_n / L by plane-section analysis (validation/, docs/validation.md "Section analysis") for bars
// of `per_layer` D20 at the four layer depths of the test.
double section_shear(const std::vector<double>& per_layer, double fc) {
  validation::RectSection section{kDepth, kWidth, {}};
  const double pitch = (kDepth - 2.0 * kCoverToAxis) / 3.0;
  for (std::size_t k = 0; k < per_layer.size(); ++k)
    section.bars.push_back({kCoverToAxis + pitch * static_cast<double>(k), per_layer[k] * kBarArea});
  validation::Concrete concrete;
  concrete.fc = fc;
  validation::SteelGrade steel;
  steel.E = 200e9;
  steel.fy = 511e6;
  steel.fu_over_fy = 675.0 / 511.0;
  steel.eps_u = 0.10;
  return validation::nominal_strength(section, concrete, steel, kAxialLoad).moment / kShearSpan;
}

std::string pct(double drift) {
  if (std::isnan(drift)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", drift * 100.0);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "published-column", run_path, mdem_path, size_mm, speed_mm, seed;
  int threads = 1;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--out")) out_dir = argv[k + 1];
    else if (!std::strcmp(argv[k], "--run")) run_path = argv[k + 1];
    else if (!std::strcmp(argv[k], "--mdem")) mdem_path = argv[k + 1];
    else if (!std::strcmp(argv[k], "--size")) size_mm = argv[k + 1];
    else if (!std::strcmp(argv[k], "--speed")) speed_mm = argv[k + 1];
    else if (!std::strcmp(argv[k], "--seed")) seed = argv[k + 1];
    else if (!std::strcmp(argv[k], "--threads")) threads = std::atoi(argv[k + 1]);
    else {
      std::fprintf(stderr,
                   "usage: %s [--out DIR] [--size MM] [--speed MM_PER_S] [--seed S] [--threads N] [--mdem PATH] "
                   "[--run RUN.h5]\n",
                   argv[0]);
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(stderr, "%s: option %s needs a value\n", argv[0], argv[argc - 1]);
    return 2;
  }
  const fs::path source = MDEM_SOURCE_DIR;
  const fs::path scenario = source / "scenarios/validation/tanaka-park-1990-unit5.yaml";
  fs::create_directories(out_dir);
  if (run_path.empty()) {
    if (mdem_path.empty()) mdem_path = (fs::absolute(argv[0]).parent_path().parent_path() / "mdem").string();
    std::string text = read_text(scenario.string());
    const auto replace = [&](const std::string& from, const std::string& to) {
      const auto p = text.find(from);
      if (p == std::string::npos) {
        std::fprintf(stderr, "%s: `%s` not found\n", scenario.c_str(), from.c_str());
        std::exit(2);
      }
      text.replace(p, from.size(), to);
    };
    // The copy in out_dir finds the material where the original does.
    replace("../../materials/c30.material.yaml", (source / "materials/c30.material.yaml").string());
    if (!seed.empty()) replace("seed: 1 ", "seed: " + seed + " ");
    if (!size_mm.empty()) replace("packing: {diameter: 50 mm}", "packing: {diameter: " + size_mm + " mm}");
    if (!speed_mm.empty()) {
      replace("speed: 10 mm/s", "speed: " + speed_mm + " mm/s");
      // The start, then 5% drift over at most 1.70 m (the cap's height varies with the packing).
      replace("duration: 8.8 s", "duration: " + std::to_string(0.3 + 0.05 * 1.70 / (std::atof(speed_mm.c_str()) * 1e-3)) + " s");
    }
    const fs::path copy = fs::path(out_dir) / "scenario.yaml";
    write_atomically(copy, text);
    run_path = (fs::path(out_dir) / "run.h5").string();
    fs::remove(run_path);  // never analyse an earlier run's file if this one writes none
    const std::string cmd = "'" + mdem_path + "' run '" + copy.string() + "' -o '" + run_path + "' --force -q --threads " +
                            std::to_string(threads);
    std::fprintf(stderr, "%s\n", cmd.c_str());
    // A run that stopped early (exit 4: unstable, e.g. a disc thrown out as the column collapses)
    // still wrote run.h5, marked incomplete: its curve up to there is the result.
    const int status = std::system(cmd.c_str());
    if (status != 0 && !fs::exists(run_path)) {
      std::fprintf(stderr, "the run failed and wrote no %s\n", run_path.c_str());
      return 1;
    }
    if (status != 0) std::fprintf(stderr, "the run stopped early (status %d); analysing what it wrote\n", status);
  }

  // The DEM: the pushover's force against the cap's drift.
  reports::RunFile run(run_path);
  const double height = run.meta().actuator_height;
  if (!(height > 0.0)) {
    std::fprintf(stderr, "%s: no pushover (/meta actuator_height)\n", run_path.c_str());
    return 2;
  }
  const std::vector<double>& time = run.series_time();
  const std::vector<double> force = run.series("actuator_force"), disp = run.series("actuator_displacement");
  const std::vector<double> kinetic = run.series("kinetic_energy");
  const double dt = time.size() > 1 ? time[1] - time[0] : 1.0;
  const auto half = static_cast<std::ptrdiff_t>(std::lround(0.05 / dt));
  std::vector<double> smooth(force.size());
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(force.size()); ++k) {
    const std::ptrdiff_t a = std::max<std::ptrdiff_t>(0, k - half);
    const std::ptrdiff_t b = std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(force.size()) - 1, k + half);
    double s = 0.0;
    for (std::ptrdiff_t j = a; j <= b; ++j) s += force[static_cast<std::size_t>(j)];
    smooth[static_cast<std::size_t>(k)] = s / static_cast<double>(b - a + 1);
  }
  // The quasi-static part: up to the first sample whose kinetic energy exceeds 1 kJ, as in
  // bench/pushover_validation.cpp. After that the column is collapsing under its constant axial
  // load and the actuator's force is an impact, not a resistance (shown, not compared).
  std::size_t quasi = std::min(disp.size(), kinetic.size());
  for (std::size_t k = 0; k < quasi; ++k)
    if (kinetic[k] > 1000.0) {
      quasi = k;
      break;
    }
  const double collapse_drift = quasi < std::min(disp.size(), kinetic.size()) ? disp[quasi] / height : kNaN;
  const auto head = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(quasi));
  };
  const Curve dem = envelope(head(disp), head(smooth), height, 1.0);
  const Curve dem_all = envelope(disp, smooth, height, 1.0);

  // The test: the envelope of each direction and their mean.
  std::vector<double> mdisp, mforce;
  read_measured((source / "bench/data/tanaka-park-1990-unit5.csv").string(), mdisp, mforce);
  const Curve pos = envelope(mdisp, mforce, kShearSpan, 1.0), neg = envelope(mdisp, mforce, kShearSpan, -1.0);
  Curve mean;
  const double last = std::min(pos.drift.back(), neg.drift.back());
  for (double x = 0.001; x <= last + 1e-12; x += 0.001) {
    mean.drift.push_back(x);
    mean.force.push_back(0.5 * (at(pos, x) + at(neg, x)));
  }

  std::ostringstream rows;
  rows << "drift_pct,measured_pos_kN,measured_neg_kN,measured_kN,computed_kN,computed_after_collapse_kN\n";
  const auto kn = [](double f) { return std::isnan(f) ? std::string() : std::to_string(f / 1e3); };
  for (double x = 0.001; x <= std::max(last, dem_all.drift.empty() ? 0.0 : dem_all.drift.back()) + 1e-12; x += 0.001) {
    const bool after = dem.drift.empty() || x > dem.drift.back();
    rows << pct(x) << ',' << kn(at(pos, x)) << ',' << kn(at(neg, x)) << ',' << kn(at(mean, x)) << ','
         << kn(at(dem, x)) << ',' << (after ? kn(at(dem_all, x)) : std::string()) << '\n';
  }
  write_atomically(fs::path(out_dir) / "published_column.csv", rows.str());

  const Strength sm = strength(mean), sp = strength(pos), sn = strength(neg);
  Strength sd = strength(dem);
  if (std::isnan(sd.loss_drift) && !std::isnan(collapse_drift)) sd.loss_drift = collapse_drift;
  const double ratio = sd.peak / sm.peak;
  const bool peak_met = std::abs(ratio - 1.0) <= 0.20;
  // The measured envelope keeps more than 80% of its peak up to its last drift, so its drift at 20%
  // strength loss is only bounded below: the DEM meets the ±30% bar if it too keeps 80% up to
  // 0.7 × that drift.
  bool loss_met = false;
  std::string loss_how;
  if (!std::isnan(sm.loss_drift)) {
    loss_met = !std::isnan(sd.loss_drift) && std::abs(sd.loss_drift / sm.loss_drift - 1.0) <= 0.30;
    loss_how = "within 30% of the measured drift";
  } else {
    const double bound = 0.7 * sm.last_drift;
    loss_met = std::isnan(sd.loss_drift) ? sd.last_drift >= bound : sd.loss_drift >= bound;
    loss_how = "measured not reached by " + pct(sm.last_drift) + "%: computed must be >= " + pct(bound) + "%";
  }
  const double vn_test = section_shear({4, 2, 2, 4}, 32e6), vn_dem = section_shear({3, 3, 3, 3}, 30.43e6);

  std::ostringstream s;
  s << "quantity,value,unit\n";
  s << "dem_actuator_height," << height << ",m\n";
  s << "dem_discs," << run.particle_count() << ",\n";
  s << "measured_peak_mean," << sm.peak / 1e3 << ",kN\n";
  s << "measured_peak_pos," << sp.peak / 1e3 << ",kN\n";
  s << "measured_peak_neg," << sn.peak / 1e3 << ",kN\n";
  s << "measured_peak_drift," << pct(sm.peak_drift) << ",%\n";
  s << "measured_loss20_drift," << pct(sm.loss_drift) << ",% (empty: not reached)\n";
  s << "measured_last_drift," << pct(sm.last_drift) << ",%\n";
  s << "computed_peak," << sd.peak / 1e3 << ",kN\n";
  s << "computed_peak_drift," << pct(sd.peak_drift) << ",%\n";
  s << "computed_loss20_drift," << pct(sd.loss_drift) << ",% (or the collapse; empty: not reached)\n";
  s << "computed_last_drift," << pct(sd.last_drift) << ",%\n";
  s << "computed_collapse_drift," << pct(collapse_drift) << ",% (kinetic energy > 1 kJ: the computed curve ends; empty: never)\n";
  s << "peak_ratio," << ratio << ",computed / measured\n";
  s << "peak_within_20pct," << (peak_met ? "met" : "NOT met") << ",\n";
  s << "loss20_within_30pct," << (loss_met ? "met" : "NOT met") << "," << loss_how << "\n";
  s << "section_Vn_test_layout," << vn_test / 1e3 << ",kN (M_n/L: 4-2-2-4 bars f'c 32 MPa)\n";
  s << "section_Vn_dem_layout," << vn_dem / 1e3 << ",kN (M_n/L: 3-3-3-3 bars f'c 30.43 MPa)\n";
  write_atomically(fs::path(out_dir) / "summary.csv", s.str());
  std::fputs(s.str().c_str(), stdout);

  // The figure: the measured history (grey), its envelopes, the DEM's curve.
  std::vector<reports::LineSeries> lines;
  // Both directions folded onto positive drift, so the monotonic DEM curve lies on both envelopes.
  reports::LineSeries hist{{}, {}, "measured history, |drift| (PEER SPD)", 7, 1, 0.8, false};
  for (std::size_t k = 0; k < mdisp.size(); ++k) {
    hist.x.push_back(100.0 * std::abs(mdisp[k]) / kShearSpan);
    hist.y.push_back(mdisp[k] >= 0.0 ? mforce[k] / 1e3 : -mforce[k] / 1e3);
  }
  lines.push_back(hist);
  const auto as_line = [](const Curve& c, const std::string& label, int colour, int style) {
    reports::LineSeries l{{}, {}, label, colour, style, 1.8, false};
    for (std::size_t k = 0; k < c.drift.size(); ++k) {
      l.x.push_back(100.0 * c.drift[k]);
      l.y.push_back(c.force[k] / 1e3);
    }
    return l;
  };
  lines.push_back(as_line(pos, "measured envelope, + direction", 3, 2));
  lines.push_back(as_line(neg, "measured envelope, - direction", 4, 2));
  lines.push_back(as_line(mean, "measured envelope, mean", 1, 1));
  if (dem_all.drift.size() > dem.drift.size()) lines.push_back(as_line(dem_all, "DEM after collapse (kinetic energy > 1 kJ)", 5, 3));
  lines.push_back(as_line(dem, "DEM, monotonic, quasi-static", 2, 1));
  reports::PlotAxes axes;
  axes.legend_bottom_right = true;
  const reports::PlotResult fig =
      reports::plot_lines(out_dir, "published_column", "Tanaka & Park (1990) Unit 5: lateral force against drift",
                          "drift [%]", "lateral force (column shear) [kN]", lines, axes);
  if (fig.png.empty()) std::fprintf(stderr, "no figure: %s\n", fig.note.c_str());
  return 0;
}
