// Every number in summary.json equals one computed here from the data written to run.h5.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "json_read.hpp"
#include "reports/report.hpp"
#include "run_h5.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Thresholds as docs/report.md states them.
std::string state_of(double v, const double (&b)[4]) {
  const char* names[] = {"none", "slight", "moderate", "severe", "collapse"};
  for (int k = 0; k < 4; ++k)
    if (v < b[k]) return names[k];
  return names[4];
}
constexpr double index_bounds[4] = {0.005, 0.05, 0.15, 0.40};
constexpr double drift_bounds[4] = {0.001, 0.005, 0.01, 0.02};

struct Expected {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;
};

// The straightforward reading of the contract, from the in-memory data (not the file).
Expected expected_for(const test::RunData& r, const std::string& file, const std::string& prefix) {
  Expected e;
  auto& n = e.numbers;
  const std::size_t N = r.radius.size(), M = r.bond_i.size();
  n[prefix + "steps"] = static_cast<double>(r.meta_ints.at("steps"));
  n[prefix + "dt"] = r.meta_doubles.at("dt");
  n[prefix + "end_time"] = r.meta_doubles.at("end_time");
  n[prefix + "time_reached"] = std::max(r.frame_time.back(), r.series_time.empty() ? 0.0 : r.series_time.back());
  n[prefix + "particles"] = static_cast<double>(N);
  n[prefix + "bonds"] = static_cast<double>(M);
  n[prefix + "frames"] = static_cast<double>(r.frame_time.size());
  double nt = 0, ns = 0;
  for (uint8_t c : r.crack_cause) (c == 1 ? nt : ns) += 1;
  n[prefix + "cracks.tension"] = nt;
  n[prefix + "cracks.shear"] = ns;
  n[prefix + "cracks.total"] = nt + ns;
  n[prefix + "damage_index"] = (nt + ns) / static_cast<double>(M);
  double area = 0;
  for (double rad : r.radius) area += 2 * rad * 2 * rad * std::sqrt(3.0) / 2;
  n[prefix + "area"] = area;
  n[prefix + "crack_density"] = (nt + ns) / area;
  n[prefix + "lost_discs"] = static_cast<double>(r.lost_discs.size());
  double zlo = 1e9, zhi = -1e9, xlo = 1e9, xhi = -1e9;
  for (std::size_t i = 0; i < N; ++i) {
    if (r.support[i]) continue;
    xlo = std::min(xlo, r.initial_position[2 * i] - r.radius[i]);
    xhi = std::max(xhi, r.initial_position[2 * i] + r.radius[i]);
    zlo = std::min(zlo, r.initial_position[2 * i + 1] - r.radius[i]);
    zhi = std::max(zhi, r.initial_position[2 * i + 1] + r.radius[i]);
  }
  const double H = zhi - zlo;
  n[prefix + "structure_height"] = H;
  n[prefix + "structure_width"] = xhi - xlo;
  const std::vector<double>& top = r.series.at("top_displacement");
  double peak = 0;
  for (double u : top) peak = std::max(peak, std::abs(u));
  const std::size_t last = static_cast<std::size_t>(std::ceil(0.05 * static_cast<double>(top.size())));
  double sum = 0;
  for (std::size_t k = top.size() - last; k < top.size(); ++k) sum += top[k];
  n[prefix + "max_drift"] = peak / H;
  n[prefix + "peak_top_displacement"] = peak;
  n[prefix + "residual_drift"] = std::abs(sum / static_cast<double>(last)) / H;
  double vmax = 0;
  for (double v : r.series.at("base_shear")) vmax = std::max(vmax, std::abs(v));
  n[prefix + "peak_base_shear"] = vmax;
  for (const char* name : {"fracture_work", "crushing_work"})  // the last sample; null without the series
    if (r.series.count(name)) n[prefix + name] = r.series.at(name).back();

  const std::string by_index = state_of((nt + ns) / static_cast<double>(M), index_bounds);
  const std::string by_drift = state_of(peak / H, drift_bounds);
  e.strings[prefix + "damage_state_by_index"] = by_index;
  e.strings[prefix + "damage_state_by_drift"] = by_drift;
  const char* order[] = {"none", "slight", "moderate", "severe", "collapse"};
  auto rank = [&](const std::string& s) { return std::find(std::begin(order), std::end(order), s) - std::begin(order); };
  e.strings[prefix + "damage_state"] = rank(by_index) >= rank(by_drift) ? by_index : by_drift;
  e.strings[prefix + "file"] = file;
  e.strings[prefix + "scenario_name"] = r.meta_strings.at("scenario_name");
  e.strings[prefix + "status"] = r.meta_strings.at("status");

  for (std::size_t d = 0; d < r.divisions.size(); ++d) {
    const std::string p = prefix + "divisions." + r.divisions[d] + ".";
    double particles = 0, bonds = 0, dt = 0, ds = 0, darea = 0;
    for (std::size_t i = 0; i < N; ++i)
      if (r.division[i] == static_cast<int>(d)) particles += 1, darea += 2 * r.radius[i] * 2 * r.radius[i] * std::sqrt(3.0) / 2;
    for (std::size_t b = 0; b < M; ++b) bonds += r.bond_division[b] == static_cast<int>(d);
    for (std::size_t k = 0; k < r.crack_bond.size(); ++k)
      if (r.bond_division[r.crack_bond[k]] == static_cast<int>(d)) (r.crack_cause[k] == 1 ? dt : ds) += 1;
    n[p + "particles"] = particles;
    n[p + "bonds"] = bonds;
    n[p + "cracks_tension"] = dt;
    n[p + "cracks_shear"] = ds;
    n[p + "damage_index"] = bonds > 0 ? (dt + ds) / bonds : 0.0;
    n[p + "area"] = darea;
    n[p + "crack_density"] = (dt + ds) / darea;
    e.strings[p + "damage_state"] = state_of(bonds > 0 ? (dt + ds) / bonds : 0.0, index_bounds);
  }
  return e;
}

void expect_matches(const test::FlatJson& got, const Expected& want) {
  // Same set of numeric keys: no number in the file goes unchecked.
  std::vector<std::string> got_keys, want_keys;
  for (const auto& [k, v] : got.numbers) got_keys.push_back(k);
  for (const auto& [k, v] : want.numbers) want_keys.push_back(k);
  EXPECT_EQ(got_keys, want_keys);
  for (const auto& [k, v] : want.numbers) {
    auto it = got.numbers.find(k);
    if (it == got.numbers.end()) continue;
    // Numbers are written to read back exactly; the tolerance only covers summation order.
    EXPECT_NEAR(it->second, v, 1e-12 * std::max(1.0, std::abs(v))) << k;
  }
  for (const auto& [k, v] : want.strings) {
    auto it = got.strings.find(k);
    ASSERT_NE(it, got.strings.end()) << k;
    EXPECT_EQ(it->second, v) << k;
  }
}

TEST(Summary, EveryNumberMatchesTheRunFile) {
  const fs::path dir = test::temp_dir("summary");
  test::RunData data = test::wall_run(12, 8, 11, 40);
  data.lost_discs = {"disc 3 (wall) left the model's bounds at t = 0.5 s and was frozen at (0, -40) m"};
  for (double t : data.series_time) {  // energies dissipated so far: they only grow
    data.series["fracture_work"].push_back(3.0 * t);
    data.series["crushing_work"].push_back(10.0 * t * t + 0.25);
  }
  const std::string run = (dir / "run.h5").string();
  test::write_run(run, data);
  ReportOptions opt;
  opt.pdf = false;
  opt.animation = false;
  generate_report({run}, (dir / "report").string(), opt);
  const test::FlatJson j = test::JsonReader(slurp(dir / "report" / "summary.json")).parse();
  expect_matches(j, expected_for(data, run, ""));
  EXPECT_EQ(j.strings.at("schema"), "mdem-summary/1");
  EXPECT_TRUE(j.bools.at("complete"));
  // The footing's discs are all ground supports: a support, not a member.
  EXPECT_TRUE(j.bools.at("divisions.footing.support"));
  EXPECT_FALSE(j.bools.at("divisions.wall.support"));
}

TEST(Summary, SeveralRunsGoUnderRuns) {
  const fs::path dir = test::temp_dir("summary_runs");
  test::RunData a = test::wall_run(12, 8, 11, 40);
  test::RunData b = test::wall_run(10, 7, 6, 90);
  b.meta_strings["scenario_name"] = "second \"quoted\" run\\with\ttab";
  b.meta_ints["complete"] = 0;
  b.meta_strings["status"] = "unstable: NaN at step 5";
  const std::string ra = (dir / "a.h5").string(), rb = (dir / "b.h5").string();
  test::write_run(ra, a);
  test::write_run(rb, b);
  ReportOptions opt;
  opt.pdf = false;
  opt.animation = false;
  generate_report({ra, rb}, (dir / "report").string(), opt);
  const test::FlatJson j = test::JsonReader(slurp(dir / "report" / "summary.json")).parse();
  ASSERT_EQ(j.array_sizes.at("runs"), 2u);
  Expected want = expected_for(a, ra, "runs[0].");
  const Expected wb = expected_for(b, rb, "runs[1].");
  want.numbers.insert(wb.numbers.begin(), wb.numbers.end());
  want.strings.insert(wb.strings.begin(), wb.strings.end());
  expect_matches(j, want);
  EXPECT_FALSE(j.bools.at("runs[1].complete"));
}

TEST(Summary, NoTopDisplacementGivesNullDrift) {
  const fs::path dir = test::temp_dir("summary_null");
  test::RunData data = test::wall_run(8, 5, 3, 5);
  data.series.erase("top_displacement");
  data.series.erase("base_shear");
  const std::string run = (dir / "run.h5").string();
  test::write_run(run, data);
  ReportOptions opt;
  opt.pdf = false;
  opt.animation = false;
  generate_report({run}, (dir / "report").string(), opt);
  const test::FlatJson j = test::JsonReader(slurp(dir / "report" / "summary.json")).parse();
  EXPECT_TRUE(j.nulls.count("max_drift"));
  EXPECT_TRUE(j.nulls.count("peak_top_displacement"));
  EXPECT_TRUE(j.nulls.count("residual_drift"));
  EXPECT_TRUE(j.nulls.count("peak_base_shear"));
  EXPECT_TRUE(j.nulls.count("damage_state_by_drift"));
  EXPECT_TRUE(j.nulls.count("fracture_work"));  // run files from before these series
  EXPECT_TRUE(j.nulls.count("crushing_work"));
}

}  // namespace
}  // namespace mdem::reports
