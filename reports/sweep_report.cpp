// The sweep report: IDA stripes and fractiles, fragility fits per damage state, report.html,
// sweep_summary.json and the figures (PLplot through plot_lines, as the run report draws).
#include "reports/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "h5/file.hpp"
#include "mdem/input_error.hpp"
#include "reports/json.hpp"
#include "reports/plots.hpp"
#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

std::string num(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A (record, seed) pair: one IDA line.
std::string line_name(const SweepRow& r, bool several_seeds) {
  return several_seeds ? r.record + " (seed " + std::to_string(r.seed) + ")" : r.record;
}

std::string im_axis(const SweepTable& t) {
  std::string im = t.intensity_measure.empty() ? "IM" : t.intensity_measure;
  if (t.period > 0) im += ", T#d1#u = " + num(t.period, "%.3g") + " s";
  return im + " [" + t.im_unit + "]";
}

// What the page knows of the sweep, drawn and computed once.
struct SweepPage {
  std::string file, outdir, sweep_dir;
  SweepTable table;
  std::vector<StateFragility> fits;
  std::vector<IdaStripe> stripes;
  PlotResult ida_drift, ida_damage;
  std::vector<PlotResult> fragility_plots;
  std::vector<std::string> notes;
  std::size_t counted = 0, collapsed = 0;
};

// The IDA of one EDP: a line per (record, seed), collapsed runs flat at the right edge (the IDA's
// flatline), the three fractile lines across the stripes.
PlotResult ida_plot(const SweepPage& pg, const std::string& figdir, const std::string& key, const std::string& title,
                    const std::string& xlabel, double scale, bool drift) {
  const SweepTable& t = pg.table;
  std::set<int> seeds;
  for (const SweepRow& r : t.rows) seeds.insert(r.seed);
  double x_max = 0.0;
  for (const SweepRow& r : t.rows)
    if (counts(r) && !r.collapse) x_max = std::max(x_max, scale * (drift ? r.max_drift : r.damage_index));
  const double x_cap = x_max > 0 ? 1.15 * x_max : 1.0;
  std::map<std::string, std::vector<std::pair<double, double>>> lines;  // name → (im, edp)
  LineSeries collapsed_pts{{}, {}, "collapsed (drawn at the right edge)", 2, 1, 1.6, true};
  for (const SweepRow& r : t.rows) {
    if (!counts(r)) continue;
    const double x = r.collapse ? x_cap : scale * (drift ? r.max_drift : r.damage_index);
    lines[line_name(r, seeds.size() > 1)].push_back({r.im, x});
    if (r.collapse) {
      collapsed_pts.x.push_back(x_cap);
      collapsed_pts.y.push_back(r.im);
    }
  }
  std::vector<LineSeries> series;
  int k = 0;
  for (auto& [name, pts] : lines) {
    std::sort(pts.begin(), pts.end());
    LineSeries l;
    l.colour = 3;  // every record in blue, thin: the fractiles are what the eye should follow
    l.width = 0.8;
    l.label = k++ == 0 ? "one line per record" : "";
    for (const auto& [im, x] : pts) {
      l.x.push_back(x);
      l.y.push_back(im);
    }
    series.push_back(std::move(l));
  }
  const char* names[] = {"16 %", "50 %", "84 %"};
  for (std::size_t q = 0; q < 3; ++q) {
    LineSeries l;
    l.label = std::string(names[q]) + " fractile";
    l.colour = 1;
    l.width = q == 1 ? 2.6 : 1.8;
    l.style = q == 0 ? 2 : q == 1 ? 1 : 3;
    for (const IdaStripe& s : pg.stripes) {
      const double v = drift ? s.drift[q] : s.damage_index[q];
      if (std::isnan(v)) continue;
      l.x.push_back(std::isinf(v) ? x_cap : scale * v);
      l.y.push_back(s.im);
    }
    series.push_back(std::move(l));
  }
  if (!collapsed_pts.x.empty()) series.push_back(collapsed_pts);
  PlotAxes axes;
  axes.x_lo = 0.0;
  axes.x_hi = 1.05 * x_cap;
  double im_max = 0.0;
  for (const SweepRow& r : t.rows) im_max = std::max(im_max, counts(r) ? r.im : 0.0);
  axes.y_lo = 0.0;
  axes.y_hi = im_max > 0 ? 1.05 * im_max : 1.0;
  return plot_lines(figdir, key, title, xlabel, im_axis(t), series, axes);
}

PlotResult fragility_plot(const SweepPage& pg, const StateFragility& sf, const std::string& figdir) {
  double x_max = 0.0;
  for (const FragilityGroup& g : sf.observed) x_max = std::max(x_max, g.im);
  if (sf.fit.identifiable) x_max = std::max(x_max, sf.fit.theta_high);
  x_max = x_max > 0 ? 1.1 * x_max : 1.0;
  std::vector<LineSeries> series;
  if (sf.fit.identifiable) {
    LineSeries fit{{}, {}, "lognormal fit", 1, 1, 2.2, false};
    LineSeries lo{{}, {}, num(100 * sf.fit.confidence, "%.0f") + " % band", 3, 2, 1.4, false};
    LineSeries hi{{}, {}, "", 3, 2, 1.4, false};
    for (int k = 1; k <= 200; ++k) {
      const double x = x_max * k / 200.0;
      const auto [pl, ph] = sf.fit.band(x);
      fit.x.push_back(x), fit.y.push_back(sf.fit.probability(x));
      lo.x.push_back(x), lo.y.push_back(pl);
      hi.x.push_back(x), hi.y.push_back(ph);
    }
    series = {fit, lo, hi};
  }
  LineSeries obs{{}, {}, "observed fraction per level", 2, 1, 1.6, true};
  for (const FragilityGroup& g : sf.observed) {
    obs.x.push_back(g.im);
    obs.y.push_back(g.runs > 0 ? double(g.exceed) / g.runs : NAN);
  }
  series.push_back(obs);
  const std::string title =
      "P(DS ≥ " + sf.state + " | IM)" +
      (sf.fit.identifiable ? ": θ = " + num(sf.fit.theta, "%.3g") + " " + pg.table.im_unit + ", β = " + num(sf.fit.beta, "%.2f")
                           : ": not identifiable");
  PlotAxes axes;
  axes.x_lo = 0.0;
  axes.x_hi = x_max;
  axes.y_lo = -0.03;
  axes.y_hi = 1.03;
  axes.legend_bottom_right = true;
  return plot_lines(figdir, std::string("fragility_") + sf.state, title, im_axis(pg.table), "probability", series, axes);
}

std::string pct_cell(double ratio) {
  if (std::isnan(ratio)) return "<td class=\"n\">&ndash;</td>";
  if (std::isinf(ratio)) return "<td class=\"n state-collapse\">collapse</td>";
  return "<td class=\"n\">" + num(100 * ratio, "%.3g") + "</td>";
}

std::string fraction_cell(double v) {
  if (std::isnan(v)) return "<td class=\"n\">&ndash;</td>";
  if (std::isinf(v)) return "<td class=\"n state-collapse\">collapse</td>";
  return "<td class=\"n\">" + num(v, "%.3g") + "</td>";
}

std::string figure(const PlotResult& p, const std::string& caption) {
  if (p.png.empty()) return "<p class=\"note\">" + escape_html(p.title) + ": not drawn (" + escape_html(p.note) + ")</p>\n";
  std::string s = "<figure><img src=\"figures/" + escape_html(p.png) + "\" alt=\"" + escape_html(p.title) + "\">";
  s += "<figcaption class=\"note\">" + caption;
  if (!p.svg.empty()) s += " <a href=\"figures/" + escape_html(p.svg) + "\">SVG</a>";
  return s + "</figcaption></figure>\n";
}

// A link from the report folder to a file of the sweep folder.
std::string link_from(const std::string& outdir, const fs::path& target) {
  std::error_code ec;
  const fs::path rel = fs::absolute(target, ec).lexically_normal().lexically_relative(fs::absolute(outdir, ec).lexically_normal());
  return rel.empty() ? target.string() : rel.generic_string();
}

std::string theta_text(const FragilityFit& f, const std::string& unit) {
  if (f.runs == 0) return "&ndash;";
  switch (f.bound) {
    case ThetaBound::estimate: return num(f.theta, "%.3g") + " " + unit;
    case ThetaBound::above: return "&gt; " + num(f.theta, "%.3g") + " " + unit;
    case ThetaBound::below: return "&lt; " + num(f.theta, "%.3g") + " " + unit;
    case ThetaBound::between:
      return f.theta_low < f.theta_high ? num(f.theta_low, "%.3g") + " &ndash; " + num(f.theta_high, "%.3g") + " " + unit
                                        : "&asymp; " + num(f.theta, "%.3g") + " " + unit;
  }
  return "";
}

std::string page_html(const SweepPage& pg) {
  const SweepTable& t = pg.table;
  std::ostringstream o;
  const std::string title = "Sweep report: " + (t.scenario.empty() ? pg.file : t.scenario);
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape_html(title)
    << "</title><style>" << report_css()
    << ".grid{display:grid;grid-template-columns:repeat(auto-fit,minmax(520px,1fr));gap:1em}"
       "td.n{white-space:nowrap}tr.left-out td{color:#888}figure{margin:0}figure img{width:100%;max-width:720px;display:block}</style></head><body>\n";
  o << "<h1>" << escape_html(title) << "</h1>\n<table>";
  auto row = [&](const std::string& k, const std::string& v) { o << "<tr><th>" << k << "</th><td>" << v << "</td></tr>"; };
  std::set<std::string> records;
  std::set<double> levels;
  for (const SweepRow& r : t.rows) records.insert(r.record), levels.insert(r.level);
  row("sweep file", escape_html(pg.file));
  row("scenario", escape_html(t.scenario.empty() ? "(not recorded)" : t.scenario));
  row("intensity measure", escape_html(t.intensity_measure.empty() ? "(not recorded)" : t.intensity_measure) + " [" +
                               escape_html(t.im_unit) + "]" + (t.period > 0 ? ", T&#8321; = " + num(t.period, "%.3g") + " s" : ""));
  row("collapse", escape_html(t.collapse_definition.empty() ? "(not recorded)" : t.collapse_definition));
  row("runs", std::to_string(t.rows.size()) + " (" + std::to_string(records.size()) + " records &times; " +
                  std::to_string(levels.size()) + " levels); " + std::to_string(pg.counted) + " counted, " +
                  std::to_string(pg.collapsed) + " collapsed, " + std::to_string(t.rows.size() - pg.counted) + " left out");
  o << "</table>\n";
  for (const std::string& n : pg.notes) o << "<div class=\"warn\">" << escape_html(n) << "</div>\n";

  o << "<h2>Fragility</h2>\n<p class=\"note\">P(DS &ge; ds | IM = x) = &Phi;(ln(x/&theta;)/&beta;), fitted by maximum "
       "likelihood to the counted runs (Baker 2015); intervals and band: "
    << num(100 * (pg.fits.empty() ? 0.9 : pg.fits[0].fit.confidence), "%.0f")
    << "&nbsp;%, delta method on the observed information. A run reaches a state when its damage state ranks at or above "
       "it, or it collapsed.</p>\n<table class=\"fragility\"><tr><th>damage state</th><th>&theta;</th><th>&theta; interval</th>"
       "<th>&beta;</th><th>&beta; interval</th><th>runs</th><th>reached it</th><th>identifiable</th></tr>\n";
  for (const StateFragility& sf : pg.fits) {
    const FragilityFit& f = sf.fit;
    const std::string u = escape_html(t.im_unit);
    o << "<tr><td class=\"state-" << (sf.state == std::string("extensive") ? "severe" : sf.state) << "\">" << sf.state
      << "</td><td class=\"n theta\">" << theta_text(f, u) << "</td>";
    if (f.identifiable)
      o << "<td class=\"n\">" << num(f.theta_low, "%.3g") << " &ndash; " << num(f.theta_high, "%.3g") << " " << u
        << "</td><td class=\"n beta\">" << num(f.beta, "%.3g") << "</td><td class=\"n\">" << num(f.beta_low, "%.3g")
        << " &ndash; " << num(f.beta_high, "%.3g") << "</td>";
    else
      o << "<td>&ndash;</td><td class=\"n beta\">&ndash;</td><td>&ndash;</td>";
    o << "<td class=\"n\">" << f.runs << "</td><td class=\"n\">" << f.exceed << "</td><td>"
      << (f.identifiable ? "yes" : "<b>no</b>: " + escape_html(f.reason)) << "</td></tr>\n";
  }
  o << "</table>\n<div class=\"grid\">\n";
  for (std::size_t k = 0; k < pg.fragility_plots.size(); ++k)
    o << figure(pg.fragility_plots[k],
                "Fragility of " + std::string(pg.fits[k].state) +
                    (pg.fits[k].fit.identifiable ? ": the fit, its band, and the fraction of runs that reached it at each level."
                                                 : ": the fraction of runs that reached it at each level; no curve (" +
                                                       escape_html(pg.fits[k].fit.reason) + ")."));
  o << "</div>\n";

  o << "<h2>IDA curves</h2>\n<p class=\"note\">One line per record (IM against its peak response, sorted by IM). The "
       "fractiles are those of the response across the counted runs of each level (a stripe), a collapsed run counting "
       "as an infinite response: a fractile above the collapsed share is collapse, drawn at the right edge.</p>\n"
       "<div class=\"grid\">\n";
  o << figure(pg.ida_drift, "IM against max drift.") << figure(pg.ida_damage, "IM against damage index.") << "</div>\n";
  o << "<table class=\"stripes\"><tr><th rowspan=\"2\">level</th><th rowspan=\"2\">IM [" << escape_html(t.im_unit)
    << "]</th><th rowspan=\"2\">runs</th><th rowspan=\"2\">collapsed</th><th colspan=\"3\">max drift [%]</th><th colspan=\"3\">"
       "damage index</th></tr><tr><th>16 %</th><th>50 %</th><th>84 %</th><th>16 %</th><th>50 %</th><th>84 %</th></tr>\n";
  for (const IdaStripe& s : pg.stripes) {
    o << "<tr><td class=\"n\">" << num(s.level) << "</td><td class=\"n\">" << num(s.im, "%.3g") << "</td><td class=\"n\">"
      << s.runs << "</td><td class=\"n\">" << s.collapsed << "</td>";
    for (double v : s.drift) o << pct_cell(v);
    for (double v : s.damage_index) o << fraction_cell(v);
    o << "</tr>\n";
  }
  o << "</table>\n";

  std::vector<const SweepRow*> left_out;
  for (const SweepRow& r : t.rows)
    if (!counts(r)) left_out.push_back(&r);
  if (!left_out.empty()) {
    o << "<h2>Runs left out</h2>\n<p class=\"note\">Failed or unstable and not collapsed: not in the IDA nor the fits.</p><ul>\n";
    for (const SweepRow* r : left_out)
      o << "<li>" << escape_html(r->record) << ", level " << num(r->level) << ", seed " << r->seed << ": <b>"
        << escape_html(r->status.empty() ? "(no status)" : r->status) << "</b> (" << escape_html(r->run) << ")</li>\n";
    o << "</ul>\n";
  }

  o << "<h2>Runs</h2>\n<table class=\"runs-table\"><tr><th>record</th><th>level</th><th>IM [" << escape_html(t.im_unit)
    << "]</th><th>seed</th><th>max drift [%]</th><th>residual drift [%]</th><th>damage index</th><th>peak base shear [kN]</th>"
       "<th>damage state</th><th>collapse</th><th>status</th><th>wall time [s]</th><th>run</th></tr>\n";
  for (const SweepRow& r : t.rows) {
    const fs::path run = fs::path(pg.sweep_dir) / r.run;
    const fs::path report = run.parent_path() / "report.html";
    std::error_code ec;
    const bool has_report = !r.run.empty() && fs::exists(report, ec);
    const std::string state_class = r.damage_state == "extensive" ? "severe" : r.damage_state;
    o << "<tr" << (counts(r) ? "" : " class=\"left-out\"") << "><td>" << escape_html(r.record) << "</td><td class=\"n\">"
      << num(r.level) << "</td><td class=\"n\">" << num(r.im, "%.3g") << "</td><td class=\"n\">" << r.seed
      << "</td><td class=\"n\">" << num(100 * r.max_drift, "%.3g") << "</td><td class=\"n\">"
      << num(100 * r.residual_drift, "%.3g") << "</td><td class=\"n\">" << num(r.damage_index, "%.3g")
      << "</td><td class=\"n\">" << num(r.peak_base_shear / 1000, "%.4g") << "</td><td class=\"state-"
      << escape_html(state_class) << "\">" << escape_html(r.damage_state) << "</td><td>" << (r.collapse ? "yes" : "no")
      << "</td><td>" << escape_html(r.status) << "</td><td class=\"n\">" << num(r.wall_time, "%.4g") << "</td><td>";
    if (r.run.empty())
      o << "&ndash;";
    else if (has_report)
      o << "<a href=\"" << escape_html(link_from(pg.outdir, report)) << "\">report</a>";
    else
      o << "<a href=\"" << escape_html(link_from(pg.outdir, run)) << "\">run.h5</a>";
    o << "</td></tr>\n";
  }
  o << "</table>\n<p class=\"note\">Written by mdem report from " << escape_html(pg.file)
    << "; sweep_summary.json holds &theta; and &beta; per damage state.</p>\n</body></html>\n";
  return o.str();
}

Json summary(const SweepPage& pg) {
  Json j;
  j["schema"] = "mdem-sweep-summary/1";
  j["sweep"] = pg.file;
  j["scenario"] = pg.table.scenario;
  j["intensity_measure"] = pg.table.intensity_measure;
  j["im_unit"] = pg.table.im_unit;
  j["period"] = pg.table.period;
  j["runs"] = pg.table.rows.size();
  j["counted"] = pg.counted;
  j["collapsed"] = pg.collapsed;
  j["confidence"] = pg.fits.empty() ? 0.9 : pg.fits[0].fit.confidence;
  Json fr = Json::array();
  for (const StateFragility& sf : pg.fits) {
    const FragilityFit& f = sf.fit;
    Json s;
    s["state"] = sf.state;
    s["identifiable"] = f.identifiable;
    const char* bound = f.bound == ThetaBound::estimate ? "estimate"
                        : f.bound == ThetaBound::above  ? "above"
                        : f.bound == ThetaBound::below  ? "below"
                                                        : "between";
    s["theta_is"] = bound;
    s["theta"] = f.runs > 0 ? Json(f.theta) : Json(nullptr);
    s["theta_low"] = f.runs > 0 ? Json(f.theta_low) : Json(nullptr);
    s["theta_high"] = f.runs > 0 ? Json(f.theta_high) : Json(nullptr);
    s["beta"] = f.identifiable ? Json(f.beta) : Json(nullptr);
    s["beta_low"] = f.identifiable ? Json(f.beta_low) : Json(nullptr);
    s["beta_high"] = f.identifiable ? Json(f.beta_high) : Json(nullptr);
    s["runs"] = f.runs;
    s["reached"] = f.exceed;
    s["reason"] = f.reason;
    fr.push_back(s);
  }
  j["fragility"] = fr;
  Json st = Json::array();
  for (const IdaStripe& s : pg.stripes) {
    Json x;
    x["level"] = s.level;
    x["im"] = s.im;
    x["runs"] = s.runs;
    x["collapsed"] = s.collapsed;
    // +inf (collapse) becomes null in to_json_text; "collapse" says which.
    Json d = Json::array(), di = Json::array();
    for (double v : s.drift) d.push_back(std::isinf(v) ? Json("collapse") : Json(v));
    for (double v : s.damage_index) di.push_back(std::isinf(v) ? Json("collapse") : Json(v));
    x["max_drift_16_50_84"] = d;
    x["damage_index_16_50_84"] = di;
    st.push_back(x);
  }
  j["ida"] = st;
  return j;
}

}  // namespace

int damage_rank(const std::string& state) {
  if (state == "none") return 0;
  if (state == "slight") return 1;
  if (state == "moderate") return 2;
  if (state == "extensive" || state == "severe") return 3;
  if (state == "collapse") return 4;
  return -1;
}

bool reaches(const SweepRow& row, int rank) {
  if (row.collapse) return true;
  return rank < 4 && damage_rank(row.damage_state) >= rank;
}

bool counts(const SweepRow& row) { return row.status == "finished" || row.collapse; }

double counted_fractile(std::vector<double> values, double p) {
  if (values.empty()) return NAN;
  std::vector<double> finite;
  std::erase_if(values, [](double v) { return std::isnan(v); });  // a response not recorded
  if (values.empty()) return NAN;
  for (double v : values)
    if (!std::isinf(v)) finite.push_back(v);
  const double survived = static_cast<double>(finite.size()) / static_cast<double>(values.size());  // 1 − c
  p = std::clamp(p, 0.0, 1.0);
  if (finite.empty() || p > survived) return INFINITY;
  std::sort(finite.begin(), finite.end());
  const double h = (static_cast<double>(finite.size()) - 1.0) * std::min(1.0, p / survived);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const double frac = h - static_cast<double>(lo);
  if (frac == 0.0 || lo + 1 >= finite.size()) return finite[lo];
  return finite[lo] + frac * (finite[lo + 1] - finite[lo]);
}

std::vector<IdaStripe> ida_stripes(const SweepTable& table) {
  std::map<double, std::vector<const SweepRow*>> by_level;
  for (const SweepRow& r : table.rows)
    if (counts(r)) by_level[r.level].push_back(&r);
  std::vector<IdaStripe> out;
  for (const auto& [level, rows] : by_level) {
    IdaStripe s;
    s.level = level;
    s.runs = static_cast<int>(rows.size());
    std::vector<double> drift, di;
    for (const SweepRow* r : rows) {
      s.im += r->im / s.runs;
      s.collapsed += r->collapse ? 1 : 0;
      drift.push_back(r->collapse ? INFINITY : r->max_drift);
      di.push_back(r->collapse ? INFINITY : r->damage_index);
    }
    for (std::size_t q = 0; q < 3; ++q) {
      s.drift[q] = counted_fractile(drift, ida_fractiles[q]);
      s.damage_index[q] = counted_fractile(di, ida_fractiles[q]);
    }
    out.push_back(s);
  }
  std::sort(out.begin(), out.end(), [](const IdaStripe& a, const IdaStripe& b) { return a.im < b.im; });
  return out;
}

std::vector<StateFragility> fit_sweep(const SweepTable& table, const std::string& file) {
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const SweepRow& r = table.rows[k];
    if (counts(r) && !r.collapse && damage_rank(r.damage_state) < 0)
      throw InputError(file + ": /runs/damage_state: row " + std::to_string(k) + " (" + r.record + ", level " +
                       num(r.level) + ") holds \"" + r.damage_state +
                       "\", expected none, slight, moderate, extensive (or severe) or collapse");
  }
  std::vector<StateFragility> out;
  for (std::size_t s = 0; s < fragility_states.size(); ++s) {
    const int rank = static_cast<int>(s) + 1;
    StateFragility sf;
    sf.state = fragility_states[s];
    std::vector<FragilityGroup> runs;
    std::map<double, std::pair<double, FragilityGroup>> by_level;  // level → (Σ im, counts)
    for (const SweepRow& r : table.rows) {
      if (!counts(r)) continue;
      const int hit = reaches(r, rank) ? 1 : 0;
      runs.push_back({r.im, 1, hit});
      auto& [im_sum, g] = by_level[r.level];
      im_sum += r.im;
      g.runs += 1;
      g.exceed += hit;
    }
    sf.fit = fit_fragility(runs);
    for (auto& [level, v] : by_level) {
      v.second.im = v.first / v.second.runs;
      sf.observed.push_back(v.second);
    }
    out.push_back(std::move(sf));
  }
  return out;
}

bool is_sweep_input(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return fs::exists(fs::path(path) / "sweep.h5", ec);
  if (!fs::is_regular_file(path, ec) || !h5::is_hdf5(path)) return false;
  try {
    const h5::File f(path, h5::File::Mode::read);
    return f.attr_string("/", "format") == std::string("mdem-sweep");
  } catch (const h5::Error&) {
    return false;
  }
}

void generate_sweep_report(const std::string& sweep, const std::string& outdir) {
  SweepPage pg;
  std::error_code ec;
  pg.file = fs::is_directory(sweep, ec) ? (fs::path(sweep) / "sweep.h5").string() : sweep;
  pg.sweep_dir = fs::path(pg.file).parent_path().string();
  if (pg.sweep_dir.empty()) pg.sweep_dir = ".";
  pg.outdir = outdir;
  pg.table = read_sweep_table(sweep);
  pg.fits = fit_sweep(pg.table, pg.file);
  pg.stripes = ida_stripes(pg.table);
  for (const SweepRow& r : pg.table.rows) {
    pg.counted += counts(r) ? 1 : 0;
    pg.collapsed += counts(r) && r.collapse ? 1 : 0;
  }
  std::size_t nonpositive = 0;
  for (const SweepRow& r : pg.table.rows) nonpositive += counts(r) && !(r.im > 0) ? 1 : 0;
  if (pg.table.rows.empty()) pg.notes.push_back("The sweep holds no runs yet.");
  if (nonpositive)
    pg.notes.push_back(std::to_string(nonpositive) + " counted run(s) have an IM <= 0: they are in the IDA but not in the fits.");
  if (pg.counted < pg.table.rows.size())
    pg.notes.push_back(std::to_string(pg.table.rows.size() - pg.counted) +
                       " run(s) failed or were unstable without collapsing: they are left out of the IDA and the fits "
                       "(listed under \"Runs left out\").");

  const fs::path out(outdir);
  fs::create_directories(out / "figures", ec);
  if (ec) throw InputError(outdir + ": cannot create the report directory (" + ec.message() + ")");
  const std::string figdir = (out / "figures").string();
  std::string why;
  if (plplot_available(why)) {
    pg.ida_drift = ida_plot(pg, figdir, "ida_drift", "IDA: IM against max drift", "max drift [%]", 100.0, true);
    pg.ida_damage = ida_plot(pg, figdir, "ida_damage_index", "IDA: IM against damage index", "damage index (broken pore-springs)",
                             1.0, false);
    for (const StateFragility& sf : pg.fits) pg.fragility_plots.push_back(fragility_plot(pg, sf, figdir));
  } else {
    pg.ida_drift = {"ida_drift", "IDA: max drift", "", "", why};
    pg.ida_damage = {"ida_damage_index", "IDA: damage index", "", "", why};
    for (const StateFragility& sf : pg.fits)
      pg.fragility_plots.push_back({"fragility_" + sf.state, "fragility of " + sf.state, "", "", why});
  }
  write_atomically((out / "sweep_summary.json").string(), to_json_text(summary(pg)));
  write_atomically((out / "report.html").string(), page_html(pg));
}

}  // namespace mdem::reports
