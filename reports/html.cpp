// report.html: one self-contained page (inline CSS, figures beside it in figures/), one column per run.
#include <cctype>
#include <cstdio>
#include <functional>
#include <sstream>

#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

std::string esc(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string pct(double v) { return num(100 * v, "%.3g") + "&nbsp;%"; }

std::string swatch(Rgb c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "<span class=\"sw\" style=\"background:#%02x%02x%02x\"></span>", c.r, c.g, c.b);
  return buf;
}

std::string bounds(const std::array<double, 4>& b, std::size_t k, bool percent) {
  auto f = [&](double v) { return percent ? pct(v) : num(v); };
  if (k == 0) return "&lt; " + f(b[0]);
  if (k == 4) return "&ge; " + f(b[3]);
  return f(b[k - 1]) + " &ndash; " + f(b[k]);
}

const char* css = R"(
body{font-family:sans-serif;margin:1.5em;color:#222;max-width:none}
h1{font-size:1.5em;margin-bottom:.2em} h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:1.6em}
h3{font-size:1em;margin:.8em 0 .3em}
table{border-collapse:collapse;margin:.3em 0} td,th{border:1px solid #ccc;padding:.2em .5em;vertical-align:top;text-align:left}
th{background:#f3f3f3} td.n{text-align:right;font-variant-numeric:tabular-nums}
table.runs{border:none;width:100%} table.runs>tbody>tr>td{border:none;padding:0 1em 0 0}
div.stagerow{display:flex;flex-wrap:wrap;gap:.4em;margin:.2em 0 .8em} div.stagerow figure{margin:0}
div.stagerow img{max-width:100%;height:auto;display:block} div.stagerow figcaption{font-size:.85em;color:#444}
.plots img{width:100%;max-width:720px;display:block;margin-bottom:.2em}
pre{background:#f7f7f7;border:1px solid #ddd;padding:.5em;overflow:auto;max-height:30em;font-size:.85em}
.warn{background:#fff3cd;border:1px solid #e0c36b;padding:.5em;margin:.5em 0}
.note{color:#666;font-size:.9em} .sw{display:inline-block;width:1.6em;height:.7em;margin-right:.3em;vertical-align:middle}
.state-none{background:#e6f4e6}.state-slight{background:#f6f6d8}.state-moderate{background:#fde8c8}
.state-severe{background:#f9d0c4}.state-collapse{background:#e8a0a0}
)";

std::string state_cell(DamageState s) {
  return std::string("<td class=\"state-") + to_string(s) + "\">" + to_string(s) + "</td>";
}

std::string facts(const RunReport& r) {
  const RunMeta& m = r.run->meta();
  const RunSummary& s = r.summary;
  std::ostringstream o;
  o << "<table>";
  auto row = [&](const std::string& k, const std::string& v) { o << "<tr><th>" << k << "</th><td>" << v << "</td></tr>"; };
  row("run file", esc(s.file));
  row("scenario", esc(s.scenario_name.empty() ? "(no name)" : s.scenario_name));
  row("status", esc(m.status.empty() ? "(not recorded)" : m.status) + (s.complete ? " (complete)" : " (<b>incomplete</b>)"));
  row("time reached / requested", num(s.time_reached) + " s / " + (m.end_time > 0 ? num(m.end_time) + " s" : "?"));
  row("steps", std::to_string(m.steps));
  row("time step &Delta;t", num(m.dt) + " s" + (m.dt_criterion.empty() ? "" : " (" + esc(m.dt_criterion) + ")"));
  row("discs / pore-springs / frames", std::to_string(s.particles) + " / " + std::to_string(s.bonds) + " / " + std::to_string(s.frames));
  std::string divs;
  for (std::size_t d = 0; d < r.run->division_count(); ++d)
    divs += (d ? ", " : "") + swatch(division_colour(d)) + esc(r.run->division_names()[d]);
  row("divisions", divs);
  row("structure (free discs)", num(s.structure_width) + " m wide, " + num(s.structure_height) + " m high" +
                                    (m.thickness > 0 ? ", " + num(m.thickness) + " m thick" : ""));
  row("seed / threads", std::to_string(m.seed) + " / " + std::to_string(m.threads));
  if (m.step_loop_seconds > 0) row("step loop time", num(m.step_loop_seconds) + " s");
  if (m.mean_interactions > 0) row("mean interactions per step", num(m.mean_interactions));
  row("written by", "mdem " + esc(m.version) + (m.created.empty() ? "" : ", " + esc(m.created)));
  o << "</table>";
  const std::string material = yaml_block(m.scenario, "materials");
  const std::string load = yaml_block(m.scenario, "load");
  const std::string structure = yaml_block(m.scenario, "structure");
  if (!structure.empty()) o << "<h3>structure</h3><pre>" << esc(structure) << "</pre>";
  if (!material.empty()) o << "<h3>material</h3><pre>" << esc(material) << "</pre>";
  if (!load.empty()) o << "<h3>load and record</h3><pre>" << esc(load) << "</pre>";
  o << "<details><summary>scenario YAML (from /meta scenario)</summary><pre>"
    << esc(m.scenario.empty() ? "(not recorded)" : m.scenario) << "</pre></details>";
  return o.str();
}

std::string damage(const RunReport& r) {
  const RunSummary& s = r.summary;
  std::ostringstream o;
  o << "<table>";
  auto row = [&](const std::string& k, const std::string& v) {
    o << "<tr><th>" << k << "</th><td class=\"n\">" << v << "</td></tr>";
  };
  row("broken pore-springs: tension " + swatch(tension_colour), std::to_string(s.cracks_tension));
  row("broken pore-springs: shear " + swatch(shear_colour), std::to_string(s.cracks_shear));
  row("damage index (broken / " + std::to_string(s.bonds) + ")", pct(s.damage_index));
  row("crack density", num(s.crack_density) + " /m&sup2;");
  row("max drift", s.max_drift ? pct(*s.max_drift) : "&ndash;");
  row("residual drift", s.residual_drift ? pct(*s.residual_drift) : "&ndash;");
  row("peak base shear", s.peak_base_shear ? num(*s.peak_base_shear / 1000) + " kN" : "&ndash;");
  row("peak top displacement (relative to the ground)",
      s.peak_top_displacement ? num(*s.peak_top_displacement * 1000, "%.3g") + " mm" : "&ndash;");
  row("energy dissipated by cracking", s.fracture_work ? num(*s.fracture_work) + " J" : "&ndash;");
  row("energy dissipated by crushing", s.crushing_work ? num(*s.crushing_work) + " J" : "&ndash;");
  if (s.pushover) {
    const auto& p = *s.pushover;
    row("pushover: peak lateral force", num(p.peak_force / 1000) + " kN at drift " + pct(p.peak_drift));
    row("pushover: yield drift (equivalent elasto-plastic, secant at 0.75 peak)", pct(p.yield_drift));
    row(p.ultimate_reached ? "pushover: ultimate drift (below 0.8 peak)" : "pushover: last drift (did not fall below 0.8 peak)",
        pct(p.ultimate_drift));
    row("pushover: strength loss at the last drift", pct(p.strength_loss));
    row("pushover: quasi-static up to drift (kinetic energy below 1 kJ)", pct(p.quasi_static_drift));
  }
  o << "<tr><th>damage state by damage index</th>" << state_cell(s.state_by_index) << "</tr>";
  o << "<tr><th>damage state by drift</th>"
    << (s.state_by_drift ? state_cell(*s.state_by_drift) : std::string("<td>&ndash;</td>")) << "</tr>";
  o << "<tr><th>damage state</th>" << state_cell(s.state) << "</tr></table>";

  o << "<h3>per member (division)</h3><table><tr><th>division</th><th>discs</th><th>pore-springs</th>"
       "<th>tension</th><th>shear</th><th>damage index</th><th>cracks /m&sup2;</th><th>state</th></tr>";
  std::string supports;
  for (std::size_t d = 0; d < s.divisions.size(); ++d) {
    const DivisionDamage& dd = s.divisions[d];
    if (dd.support) {
      supports += (supports.empty() ? "" : ", ") + swatch(division_colour(d)) + esc(dd.name) + " (" +
                  std::to_string(dd.particles) + " discs, " + std::to_string(dd.bonds) + " pore-springs)";
      continue;
    }
    o << "<tr><td>" << swatch(division_colour(d)) << esc(dd.name) << "</td><td class=\"n\">" << dd.particles
      << "</td><td class=\"n\">" << dd.bonds << "</td><td class=\"n\">" << dd.cracks_tension << "</td><td class=\"n\">"
      << dd.cracks_shear << "</td><td class=\"n\">" << pct(dd.damage_index) << "</td><td class=\"n\">"
      << num(dd.crack_density) << "</td>" << state_cell(dd.state) << "</tr>";
  }
  o << "</table>";
  if (!supports.empty())
    o << "<p class=\"note supports\">Supports, not members (left out of this table: no pore-springs, or every disc a "
         "support disc): "
      << supports << ".</p>";
  return o.str();
}

std::string thresholds() {
  std::ostringstream o;
  o << "<table class=\"thresholds\"><tr><th>state</th><th>damage index (broken / initial pore-springs)</th>"
       "<th>max drift (|top displacement| / height)</th><th>basis of the state's lower bounds</th></tr>";
  for (std::size_t k = 0; k < 5; ++k) {
    o << "<tr>" << state_cell(static_cast<DamageState>(k)) << "<td>" << bounds(damage_thresholds.damage_index, k, true)
      << "</td><td>" << bounds(damage_thresholds.drift, k, true) << "</td><td class=\"basis\">";
    if (k == 0)
      o << "&ndash;";
    else
      o << "damage index: " << esc(damage_threshold_basis.damage_index[k - 1])
        << "; drift: " << esc(damage_threshold_basis.drift[k - 1]);
    o << "</td></tr>";
  }
  o << "</table><p class=\"note\">Basis: the drift bounds 0.5&nbsp;%, 1&nbsp;% and 2&nbsp;% are the transient drifts "
       "FEMA 356 (2000) Table C1-3 gives as typical of concrete walls at Immediate Occupancy, Life Safety and "
       "Collapse Prevention (indicative values, not acceptance criteria; for concrete frames it gives 1, 2 and "
       "4&nbsp;%, which mdem does not switch to). The 0.1&nbsp;% drift bound and every damage-index bound are "
       "mdem's own, not calibrated against tests. "
       "The run's state is the worse of the two; a member's state uses its damage index. "
       "Crack density: broken pore-springs per m&sup2; of the member's area, each disc standing for its "
       "triangular-packing cell (2r)&sup2;&middot;&radic;3/2. Residual drift: mean of the last 5&nbsp;% of the "
       "top-displacement samples over the height.</p>";
  return o.str();
}

std::string stage_grid(const RunReport& r) {
  std::ostringstream o;
  if (r.stages.empty()) return "<p class=\"note\">No frames in the run file: no stage figures.</p>";
  const double M = static_cast<double>(r.summary.bonds);
  o << "<ol class=\"note\">";
  for (std::size_t s = 0; s < r.stages.size(); ++s) {
    const Stage& st = r.stages[s];
    o << "<li>stage " << s + 1 << ": " << esc(st.label) << ", t = " << num(st.time) << " s, " << st.broken
      << " broken" << (M > 0 ? " (" + pct(st.broken / M) + ")" : "") << "</li>";
  }
  o << "</ol><p class=\"note\">Each image has a scale bar in metres; the images are shown at their own size "
       "(text 11&ndash;12 px) and wrap onto more rows when the run is wide.</p>";
  for (Panel p : all_panels) {
    const auto k = static_cast<std::size_t>(p);
    o << "<p><b>" << panel_title(p) << "</b>";
    if (p == Panel::springs)
      o << " &nbsp; " << swatch(intact_colour) << "intact " << swatch(tension_colour) << "cracked by tension "
        << swatch(shear_colour) << "cracked by shear; reinforcement (divisions named rebar... or stirrup...) bold black";
    if (p == Panel::velocity)
      o << " &nbsp; disc colour: speed <b>relative to the ground</b>, |v &minus; v<sub>ground</sub>|, where "
           "v<sub>ground</sub> is the mean velocity of the ground supports in that frame (absolute |v| when the run "
           "has no ground supports); the colour bar below each image is in m/s and shared by the stages; arrows "
           "for direction";
    if (p == Panel::force)
      o << " &nbsp; line width &prop; normal compressive force (pore-spring + contact); the key below each image "
           "gives the width of the largest force over the stages, of its half and of its quarter, in kN";
    if (!r.panel_notes[k].empty()) o << " <span class=\"note\">" << esc(r.panel_notes[k]) << "</span>";
    o << "</p><div class=\"stagerow\">";
    for (std::size_t s = 0; s < r.stages.size(); ++s) {
      const PanelFiles& f = r.panels[s][k];
      if (f.png.empty()) continue;
      o << "<figure><a href=\"" << esc(f.png) << "\"><img src=\"" << esc(f.png) << "\" width=\"" << r.view.width
        << "\" height=\"" << r.view.height << "\" alt=\"" << panel_name(p) << " stage " << s + 1 << "\"></a>"
        << "<figcaption>stage " << s + 1 << ": " << esc(r.stages[s].label);
      if (!f.svg.empty()) o << " &middot; <a href=\"" << esc(f.svg) << "\">svg</a>";
      o << "</figcaption></figure>";
    }
    o << "</div>";
  }
  return o.str();
}

std::string plots(const RunReport& r) {
  std::ostringstream o;
  o << "<div class=\"plots\">";
  for (const PlotResult& p : r.plots) {
    o << "<h3>" << esc(p.title) << "</h3>";
    if (!p.png.empty()) {
      o << "<img src=\"figures/" << esc(p.png) << "\" alt=\"" << esc(p.title) << "\">";
      if (!p.svg.empty()) o << "<a class=\"note\" href=\"figures/" << esc(p.svg) << "\">svg</a> ";
      if (!p.note.empty()) o << "<span class=\"note\">" << esc(p.note) << "</span>";
    } else {
      o << "<p class=\"note\">skipped: " << esc(p.note) << "</p>";
    }
  }
  o << "</div>";
  return o.str();
}

std::string animation(const RunReport& r) {
  if (!r.animation.empty())
    return "<img src=\"" + esc(r.animation) + "\" alt=\"crack progression\" style=\"max-width:100%\">";
  return "<p class=\"note\">" + esc(r.animation_note) + "</p>";
}

// Per division: the material the scenario named, its macroscopic properties (as calibrated) and
// the micro-parameters the run used (/divisions/*).
std::string materials(const RunReport& r) {
  const RunFile& f = *r.run;
  if (f.division_materials().empty() && f.division_micro("kn_pore").empty())
    return "<p class=\"note\">(this run file keeps no material table: written before mdem stored it)</p>";
  const std::vector<double> kn = f.division_micro("kn_pore"), beta = f.division_micro("beta"),
                            cohesion = f.division_micro("cohesion"), uf = f.division_micro("softening_opening"),
                            bars = f.division_micro("bar_area");
  auto at = [](const std::vector<double>& v, std::size_t d) { return d < v.size() ? num(v[d]) : std::string("?"); };
  std::ostringstream o;
  o << "<table class=\"materials\"><tr><th>division</th><th>material</th><th>properties (as calibrated)</th>"
       "<th>k<sub>n,p</sub> [N/m]</th><th>&beta; &minus; 1</th><th>C [N]</th><th>u<sub>f</sub> [m]</th><th>bars [mm&sup2;]</th></tr>";
  for (std::size_t d = 0; d < f.division_count(); ++d) {
    o << "<tr><td>" << swatch(division_colour(d)) << esc(f.division_names()[d]) << "</td><td>"
      << esc(d < f.division_materials().size() ? f.division_materials()[d] : "?") << "</td><td>"
      << esc(d < f.division_properties().size() ? f.division_properties()[d] : "?") << "</td><td>" << at(kn, d)
      << "</td><td>" << (d < beta.size() ? num(beta[d] - 1.0) : std::string("?")) << "</td><td>" << at(cohesion, d) << "</td><td>" << at(uf, d) << "</td><td>"
      << (d < bars.size() ? num(bars[d] * 1e6) : std::string("?")) << "</td></tr>";
  }
  o << "</table>";
  return o.str();
}

std::string notes(const RunReport& r) {
  if (r.notes.empty()) return "<p class=\"note\">none</p>";
  std::string o = "<ul>";
  for (const std::string& n : r.notes) o += "<li class=\"note\">" + esc(n) + "</li>";
  return o + "</ul>";
}

}  // namespace

std::string yaml_block(const std::string& yaml, const std::string& key) {
  std::istringstream in(yaml);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool top = !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
    if (top) {
      if (inside) break;
      inside = line.compare(0, key.size() + 1, key + ":") == 0;
    }
    if (inside) out += line + "\n";
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string escape_html(const std::string& text) { return esc(text); }
const char* report_css() { return css; }

std::string report_html(const std::vector<RunReport>& runs, const std::string& pdf_file) {
  std::ostringstream o;
  const bool many = runs.size() > 1;
  std::string title = many ? "mdem comparison of " + std::to_string(runs.size()) + " runs" : "mdem report: " + runs[0].summary.label;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(title) << "</title><style>" << css
    << "</style></head><body>\n<h1>" << esc(title) << "</h1>\n";
  for (const RunReport& r : runs)
    if (!r.summary.complete)
      o << "<div class=\"warn\">" << esc(r.summary.label) << ": the run did not reach its end time (status: "
        << esc(r.summary.status.empty() ? "not recorded" : r.summary.status)
        << "); this report shows what was written.</div>\n";
  o << "<p>";
  o << "<a href=\"summary.json\">summary.json</a>";
  if (!pdf_file.empty()) o << " &middot; <a href=\"" << esc(pdf_file) << "\">" << esc(pdf_file) << "</a>";
  o << "</p>\n";

  // One row of cells per section, one cell per run: the comparison view reads across.
  auto section = [&](const std::string& heading, const std::function<std::string(const RunReport&)>& cell) {
    // An id per section ("#stages", "#damage") so a link or a headless screenshot can go straight to it.
    std::string id;
    for (char c : heading) id += c == ' ' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    o << "<h2 id=\"" << id << "\">" << heading << "</h2>\n<table class=\"runs\"><tr>";
    for (const RunReport& r : runs) {
      o << "<td style=\"width:" << 100 / runs.size() << "%\">";
      if (many) o << "<h3>" << esc(r.summary.label) << "</h3>";
      o << cell(r) << "</td>";
    }
    o << "</tr></table>\n";
  };
  section("Run", facts);
  section("Materials", materials);
  section("Damage", damage);
  o << "<h3>damage state thresholds</h3>" << thresholds() << "\n";
  section("Stages", stage_grid);
  section("Plots", plots);
  section("Crack progression", animation);
  section("Notes", notes);
  o << "</body></html>\n";
  return o.str();
}

}  // namespace mdem::reports
