// generate_report: opens the runs, draws stages and plots, writes summary.json, report.html, report.pdf.
#include "reports/report.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "mdem/input_error.hpp"
#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

// SVG copies of stage panels grow with every disc and spring drawn; above this many the
// PNG alone is written (the page says so).
constexpr std::size_t svg_panel_limit = 30000;

std::string fmt_time(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", t);
  return buf;
}

RunReport build_run(const RunFile& run, const fs::path& outdir, const std::string& prefix, const ReportOptions& opt,
                    bool plots_ok, const std::string& plots_why) {
  RunReport r;
  r.run = &run;
  r.summary = summarize(run);
  const fs::path figdir = outdir / "figures";
  const std::vector<std::size_t> broken = broken_per_frame(run);
  r.stages = choose_stages(run, opt.stage_times, broken);
  if (!run.meta().has_complete) r.notes.push_back("/meta complete is absent: the run is treated as incomplete.");
  if (!r.summary.complete && run.meta().has_complete)
    r.notes.push_back("The run is incomplete (status: " + run.meta().status + ").");
  for (const std::string& w : run.meta().warnings) r.notes.push_back("The run warned: " + w);
  for (const std::string& f : run.meta().facts) r.notes.push_back("The model: " + f);
  for (const std::string& l : run.meta().lost) r.notes.push_back("Lost: " + l);

  r.view = make_view(run);
  std::vector<FrameData> frames;
  for (const Stage& s : r.stages) {
    frames.push_back(load_frame(run, s.frame));
    widen_scales(r.scales, run, frames.back());
  }
  const bool has_velocity = run.has_frame_velocity();
  const bool has_force = run.has_frame_bond_normal_force() || run.has_frame_contacts();
  if (!has_velocity) r.panel_notes[static_cast<std::size_t>(Panel::velocity)] = "(no /frames/velocity in the run file)";
  if (!has_force)
    r.panel_notes[static_cast<std::size_t>(Panel::force)] =
        "(no /frames/bond_normal_force or /frames/contact_* in the run file)";
  const bool svg = run.particle_count() + run.bond_count() <= svg_panel_limit;
  if (!svg)
    r.notes.push_back("Stage panels are PNG only: SVG is written up to " + std::to_string(svg_panel_limit) +
                      " discs + pore-springs.");

  r.panels.resize(r.stages.size());
  for (std::size_t s = 0; s < r.stages.size(); ++s) {
    const std::string caption = "stage " + std::to_string(s + 1) + "  t = " + fmt_time(r.stages[s].time) + " s";
    for (Panel p : all_panels) {
      if ((p == Panel::velocity && !has_velocity) || (p == Panel::force && !has_force)) continue;
      const std::string stem = prefix + "stage" + std::to_string(s + 1) + "_" + panel_name(p);
      PanelFiles& f = r.panels[s][static_cast<std::size_t>(p)];
      f.png = "figures/" + stem + ".png";
      write_panel_png((outdir / f.png).string(), run, frames[s], p, r.view, r.scales, caption);
      if (svg) {
        f.svg = "figures/" + stem + ".svg";
        write_panel_svg((outdir / f.svg).string(), run, frames[s], p, r.view, r.scales, caption);
      }
    }
  }

  if (plots_ok) {
    r.plots = make_plots(run, r.summary, figdir.string(), prefix);
  } else {
    r.notes.push_back("Plots skipped: " + plots_why + ".");
  }

  if (opt.animation) {
    std::string gif = make_animation(run, r.view, figdir.string(), prefix, r.animation_note);
    if (!gif.empty()) r.animation = "figures/" + gif;
  } else {
    r.animation_note = "Animation not requested.";
  }
  return r;
}

}  // namespace

// Writes under NAME.partial and renames, so readers never see half a file.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path + ": cannot write");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw InputError(path + ": cannot write (" + ec.message() + ")");
}

void generate_report(const std::vector<std::string>& run_files, const std::string& outdir, const ReportOptions& opt) {
  if (run_files.empty()) throw InputError("mdem report: no run file given");
  std::vector<RunFile> runs;
  runs.reserve(run_files.size());
  for (const std::string& f : run_files) runs.emplace_back(f);  // every input checked before any output
  for (const RunFile& run : runs) run.cracks();

  const fs::path out(outdir);
  std::error_code ec;
  fs::create_directories(out / "figures", ec);
  if (ec) throw InputError(outdir + ": cannot create the report directory (" + ec.message() + ")");

  std::string plots_why;
  const bool plots_ok = plplot_available(plots_why);
  std::vector<RunReport> reports;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string prefix = runs.size() > 1 ? "run" + std::to_string(k + 1) + "_" : "";
    reports.push_back(build_run(runs[k], out, prefix, opt, plots_ok, plots_why));
  }
  // Columns need distinct headings: repeat names get their file name.
  std::multiset<std::string> labels;
  for (const RunReport& r : reports) labels.insert(r.summary.label);
  for (std::size_t k = 0; k < reports.size(); ++k)
    if (labels.count(reports[k].summary.label) > 1)
      reports[k].summary.label += " (" + std::to_string(k + 1) + ": " + fs::path(reports[k].summary.file).filename().string() + ")";

  write_atomically((out / "summary.json").string(), summary_json(reports));

  std::string pdf_file;
  if (opt.pdf) {
    const fs::path tmp = out / "report.pdf.partial";
    write_pdf(tmp.string(), out.string(), reports);
    fs::rename(tmp, out / "report.pdf", ec);
    if (ec) throw InputError((out / "report.pdf").string() + ": cannot write (" + ec.message() + ")");
    pdf_file = "report.pdf";
  }
  write_atomically((out / "report.html").string(), report_html(reports, pdf_file));
}

}  // namespace mdem::reports
