// What generate_report hands to its writers (HTML, PDF, JSON, animation): internal to reports/.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "reports/damage.hpp"
#include "reports/figures.hpp"
#include "reports/plots.hpp"
#include "reports/report.hpp"
#include "reports/run_file.hpp"
#include "reports/stages.hpp"

namespace mdem::reports {

struct PanelFiles {
  std::string png, svg;  // relative to the report directory ("figures/stage1_springs.png"); svg may be empty
};

// Everything drawn for one run.
struct RunReport {
  const RunFile* run = nullptr;
  RunSummary summary;
  std::vector<Stage> stages;
  std::vector<std::array<PanelFiles, 4>> panels;  // [stage][Panel]
  std::array<std::string, 4> panel_notes;          // why a kind of panel is missing, per Panel
  std::vector<PlotResult> plots;                   // file names relative to figures/
  std::string animation;                           // relative to the report directory, empty if none
  std::string animation_note;
  std::vector<std::string> notes;
  View view;
  PanelScales scales;
};

// summary.json text: one run object, or {"schema", "runs": [...]} for several.
std::string summary_json(const std::vector<RunReport>& runs);

std::string report_html(const std::vector<RunReport>& runs, const std::string& pdf_file);  // pdf_file empty: none

// report.pdf: per run a page of facts and the damage table, then the stage panels (the
// PNGs under `outdir`, drawn as vectors where a PNG is missing).
void write_pdf(const std::string& path, const std::string& outdir, const std::vector<RunReport>& runs);

// HTML-escaped text (& < > " '), and the style sheet of report.html, for the other pages of reports/.
std::string escape_html(const std::string& text);
const char* report_css();

// Writes `text` to PATH.partial, then renames it to PATH, so readers never see half a file.
// Throws mdem::InputError "PATH: cannot write (...)".
void write_atomically(const std::string& path, const std::string& text);

// The top-level block `key:` of a YAML text, as written (no YAML parser in reports/).
std::string yaml_block(const std::string& yaml, const std::string& key);

// Renders the springs panel of every frame (at most 200, evenly spaced, 10 frames/s) into
// <figdir>/<prefix>cracks.gif with giflib, in-process (written as .partial, then renamed).
// Returns the GIF's file name relative to figdir, or empty with `note` saying why not.
std::string make_animation(const RunFile& run, const View& view, const std::string& figdir,
                           const std::string& prefix, std::string& note);

}  // namespace mdem::reports
