// The sweep report (reports/sweep_report.hpp): IDA fractiles by hand, which runs count and reach
// which state, and the page and sweep_summary.json it writes for a synthetic sweep.
#include "reports/sweep_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mdem/input_error.hpp"
#include "run_h5.hpp"
#include "sweep_h5.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

SweepRow run(const std::string& record, double level, double drift, double di, bool collapse = false) {
  SweepRow r;
  r.record = record;
  r.level = level;
  r.im = level;
  r.max_drift = drift;
  r.damage_index = di;
  r.collapse = collapse;
  r.damage_state = collapse ? "collapse" : "moderate";
  r.status = "finished";
  return r;
}

TEST(SweepReport, CountedFractilesTreatCollapseAsInfinite) {
  EXPECT_DOUBLE_EQ(counted_fractile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(counted_fractile({3, 1, 2}, 0.16), 1.32);  // h = 2·0.16 = 0.32
  // One of four collapsed: up to 75 % the fractile is that of the three finite values at p/0.75.
  EXPECT_DOUBLE_EQ(counted_fractile({4, INFINITY, 1, 2}, 0.5), 2.0 + (2.0 * 0.5 / 0.75 - 1.0) * (4.0 - 2.0));  // h = 4/3
  EXPECT_DOUBLE_EQ(counted_fractile({4, INFINITY, 1, 2}, 0.75), 4.0);
  EXPECT_TRUE(std::isinf(counted_fractile({4, INFINITY, 1, 2}, 0.76)));
  EXPECT_TRUE(std::isinf(counted_fractile({INFINITY, INFINITY}, 0.16)));
  EXPECT_TRUE(std::isnan(counted_fractile({}, 0.5)));
  EXPECT_DOUBLE_EQ(counted_fractile({NAN, 3, 1, 2}, 0.5), 2.0);  // not recorded: left out
}

TEST(SweepReport, IdaFractilesOfAHandMadeTable) {
  // Three records at three levels; record c collapses at 0.4, records a and c at 0.6.
  SweepTable t;
  t.rows = {run("a", 0.2, 0.002, 0.01), run("b", 0.2, 0.004, 0.03), run("c", 0.2, 0.003, 0.02),
            run("a", 0.4, 0.010, 0.10), run("b", 0.4, 0.006, 0.05), run("c", 0.4, 0.05, 0.9, true),
            run("a", 0.6, 0.06, 1.0, true), run("b", 0.6, 0.020, 0.30), run("c", 0.6, 0.07, 1.0, true)};
  SweepRow failed = run("d", 0.6, 0.5, 0.5);
  failed.status = "failed";  // left out: not a fourth run of the stripe
  t.rows.push_back(failed);
  const std::vector<IdaStripe> s = ida_stripes(t);
  ASSERT_EQ(s.size(), 3u);
  // 0.2: no collapse, sorted 0.002 0.003 0.004; h = 0.32, 1, 1.68.
  EXPECT_EQ(s[0].runs, 3);
  EXPECT_EQ(s[0].collapsed, 0);
  EXPECT_DOUBLE_EQ(s[0].im, 0.2);
  EXPECT_NEAR(s[0].drift[0], 0.00232, 1e-15);
  EXPECT_NEAR(s[0].drift[1], 0.003, 1e-15);
  EXPECT_NEAR(s[0].drift[2], 0.00368, 1e-15);
  EXPECT_NEAR(s[0].damage_index[0], 0.0132, 1e-15);
  // 0.4: one of three collapsed; the finite 0.006 0.010 at q = p/(2/3): 0.24 and 0.75; 84 % > 2/3.
  EXPECT_EQ(s[1].collapsed, 1);
  EXPECT_NEAR(s[1].drift[0], 0.006 + 0.24 * 0.004, 1e-15);
  EXPECT_NEAR(s[1].drift[1], 0.006 + 0.75 * 0.004, 1e-15);
  EXPECT_TRUE(std::isinf(s[1].drift[2]));
  EXPECT_NEAR(s[1].damage_index[1], 0.05 + 0.75 * 0.05, 1e-15);
  // 0.6: two of three collapsed: 16 % <= 1/3 is the one finite run, 50 % and 84 % collapse.
  EXPECT_EQ(s[2].runs, 3);
  EXPECT_EQ(s[2].collapsed, 2);
  EXPECT_DOUBLE_EQ(s[2].drift[0], 0.020);
  EXPECT_TRUE(std::isinf(s[2].drift[1]));
  EXPECT_TRUE(std::isinf(s[2].damage_index[2]));
}

TEST(SweepReport, RunsReachStatesByRankAndCollapse) {
  EXPECT_EQ(damage_rank("none"), 0);
  EXPECT_EQ(damage_rank("extensive"), 3);
  EXPECT_EQ(damage_rank("severe"), 3);  // reports/damage.hpp's name for it
  EXPECT_EQ(damage_rank("broken"), -1);
  SweepRow r = run("a", 0.3, 0.01, 0.1);
  r.damage_state = "moderate";
  EXPECT_TRUE(reaches(r, 1));
  EXPECT_TRUE(reaches(r, 2));
  EXPECT_FALSE(reaches(r, 3));
  r.damage_state = "collapse";  // the damage state says collapse, the sweep's definition did not
  EXPECT_TRUE(reaches(r, 3));
  EXPECT_FALSE(reaches(r, 4));
  r.collapse = true;
  EXPECT_TRUE(reaches(r, 4));
  r.status = "unstable";
  EXPECT_TRUE(counts(r));
  r.collapse = false;
  EXPECT_FALSE(counts(r));
}

TEST(SweepReport, UnknownDamageStateIsNamed) {
  SweepTable t;
  t.rows = {run("a", 0.2, 0.002, 0.01)};
  t.rows[0].damage_state = "broken";
  try {
    fit_sweep(t, "x/sweep.h5");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "x/sweep.h5: /runs/damage_state: row 0 (a, level 0.2) holds \"broken\", expected none, slight, moderate, "
              "extensive (or severe) or collapse");
  }
}

std::string theta_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The cells of `cls` in report.html, in page order.
std::vector<std::string> cells(const std::string& html, const std::string& cls) {
  std::vector<std::string> out;
  const std::string open = "<td class=\"n " + cls + "\">";
  for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
    const std::size_t from = at + open.size();
    out.push_back(html.substr(from, html.find("</td>", from) - from));
  }
  return out;
}

TEST(SweepReport, WritesThePageFiguresAndSummary) {
  const fs::path dir = test::temp_dir("sweep_report");
  const SweepTable t = test::synthetic_sweep();
  write_sweep_table(dir.string(), t);
  // One run has its own report: the table links it; the others link their run.h5.
  const fs::path own = dir / fs::path(t.rows[0].run).parent_path() / "report.html";
  fs::create_directories(own.parent_path());
  std::ofstream(own.string()) << "<html></html>";
  generate_sweep_report(dir.string(), dir.string());

  for (const char* f : {"ida_drift", "ida_damage_index", "fragility_slight", "fragility_moderate",
                        "fragility_extensive", "fragility_collapse"}) {
    EXPECT_GT(fs::file_size(dir / "figures" / (std::string(f) + ".png")), 2000u) << f;
    EXPECT_TRUE(fs::exists(dir / "figures" / (std::string(f) + ".svg"))) << f;
  }
  const std::string html = read_text(dir / "report.html");

  // θ per state, computed here from the runs (each at its own IM) independently of fit_sweep's
  // grouping: counted = finished or collapsed (71 of 72: one failed), a state reached at the
  // drift limits of synthetic_sweep or by collapse.
  const double limits[] = {0.001, 0.005, 0.01, 0.03};
  const double medians[] = {0.03, 0.15, 0.3, 0.9};
  std::vector<std::string> theta = cells(html, "theta");
  ASSERT_EQ(theta.size(), 4u);
  for (int s = 0; s < 4; ++s) {
    std::vector<FragilityGroup> g;
    for (const SweepRow& r : t.rows) {
      if (r.status == "failed") continue;
      g.push_back({r.im, 1, r.collapse || (s < 3 && r.max_drift >= limits[s]) ? 1 : 0});
    }
    const FragilityFit f = fit_fragility(g);
    if (s == 0) {
      // Every run is past slight at the lowest level: flagged, θ below 0.1 g.
      EXPECT_FALSE(f.identifiable);
      EXPECT_EQ(theta[0], "&lt; 0.1 g");
      EXPECT_NE(html.find("<b>no</b>: every run reached it"), std::string::npos);
      continue;
    }
    ASSERT_TRUE(f.identifiable) << s;
    EXPECT_EQ(theta[s], theta_text(f.theta) + " g") << fragility_states[s];
    // Eight records at the quantiles of a lognormal with β = 0.4 give back its median to within
    // the spacing of the levels (a quarter of the median at most here).
    EXPECT_NEAR(f.theta, medians[s], 0.25 * medians[s]) << fragility_states[s];
  }
  // The runs' table: one row per run, the first links its report, the others their run.h5.
  const std::size_t table = html.find("<table class=\"runs-table\">");
  ASSERT_NE(table, std::string::npos);
  const std::string runs = html.substr(table, html.find("</table>", table) - table);
  std::size_t rows = 0;
  for (std::size_t at = runs.find("<tr"); at != std::string::npos; at = runs.find("<tr", at + 1)) ++rows;
  EXPECT_EQ(rows, t.rows.size() + 1);
  EXPECT_NE(runs.find("<a href=\"runs/rec01_l0.10_s1/report.html\">report</a>"), std::string::npos);
  EXPECT_NE(runs.find("<a href=\"runs/rec01_l0.20_s1/run.h5\">run.h5</a>"), std::string::npos);
  // The failed run is listed as left out.
  EXPECT_NE(html.find("<h2>Runs left out</h2>"), std::string::npos);
  EXPECT_NE(html.find("rec03, level 1.5, seed 1: <b>failed</b>"), std::string::npos);
  for (const char* f : {"figures/ida_drift.png", "figures/ida_damage_index.png", "figures/fragility_collapse.png"})
    EXPECT_NE(html.find(f), std::string::npos) << f;

  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "sweep_summary.json"));
  EXPECT_EQ(j["runs"], 72);
  EXPECT_EQ(j["counted"], 71);
  ASSERT_EQ(j["fragility"].size(), 4u);
  EXPECT_EQ(j["fragility"][3]["state"], "collapse");
  EXPECT_EQ(j["fragility"][3]["identifiable"], true);
  EXPECT_EQ(theta_text(j["fragility"][3]["theta"].get<double>()) + " g", theta[3]);
  EXPECT_EQ(j["fragility"][0]["theta_is"], "below");
  EXPECT_TRUE(j["fragility"][0]["beta"].is_null());
  EXPECT_EQ(j["ida"].size(), 9u);
  // No temporaries are left.
  EXPECT_FALSE(fs::exists(dir / "report.html.partial"));
  EXPECT_FALSE(fs::exists(dir / "sweep_summary.json.partial"));
}

TEST(SweepReport, EmptyFailedAndOneLevelSweepsStillWriteAPage) {
  SweepTable empty = test::synthetic_sweep(1);
  empty.rows.clear();
  SweepTable failed = test::synthetic_sweep(2);
  for (SweepRow& r : failed.rows) r.status = "failed", r.collapse = false;
  SweepTable one = test::synthetic_sweep(4);
  std::erase_if(one.rows, [](const SweepRow& r) { return r.level != 1.0; });
  int k = 0;
  for (const SweepTable* t : {&empty, &failed, &one}) {
    const fs::path dir = test::temp_dir("sweep_degenerate" + std::to_string(k++));
    write_sweep_table(dir.string(), *t);
    generate_sweep_report(dir.string(), (dir / "out").string());
    const std::string html = read_text(dir / "out" / "report.html");
    const std::vector<std::string> theta = cells(html, "theta");
    EXPECT_EQ(theta.size(), 4u);
    if (t == &one) {
      EXPECT_EQ(theta[3], "&asymp; 1 g");  // one IM: θ is that IM, flagged
      EXPECT_NE(html.find("<b>no</b>: one IM only (1): its fraction"), std::string::npos);
    } else {
      EXPECT_EQ(theta[3], "&ndash;");  // no counted run
      EXPECT_NE(html.find("<b>no</b>: no runs"), std::string::npos);
    }
    for (const char* bad : {">nan", ">inf", ">-nan", ">-inf", "nan ", " inf ", "-inf"})  // printf of NaN, ±∞
      EXPECT_EQ(html.find(bad), std::string::npos) << bad << " in the page of sweep " << k - 1;
    EXPECT_TRUE(fs::exists(dir / "out" / "figures" / "ida_drift.png"));
  }
}

TEST(SweepReport, ASweepIsRecognisedByFolderOrFile) {
  const fs::path dir = test::temp_dir("sweep_detect");
  EXPECT_FALSE(is_sweep_input(dir.string()));
  write_sweep_table(dir.string(), test::synthetic_sweep(2));
  EXPECT_TRUE(is_sweep_input(dir.string()));
  EXPECT_TRUE(is_sweep_input((dir / "sweep.h5").string()));
  EXPECT_FALSE(is_sweep_input((dir / "sweep.csv").string()));
}

}  // namespace
}  // namespace mdem::reports
