// `mdem report`: one or more run.h5 files → report.html, summary.json, figures/ (docs/report.md).
#pragma once
#include <string>
#include <vector>

namespace mdem::reports {

struct ReportOptions {
  std::vector<double> stage_times;  // s; empty: automatic stages (first crack, 1%, 5%, 20% broken, end)
  bool pdf = true;                  // also write report.pdf (cairo)
  bool animation = true;            // crack progression GIF (giflib, in-process)
};

// Writes outdir/report.html, outdir/summary.json, outdir/figures/*.png|svg (and
// report.pdf, figures/*cracks.gif). All inputs are opened and checked before anything is
// written. Throws mdem::InputError with a one-line message naming the file for unreadable
// input ("run.h5: missing dataset /frames/bond_state", "x.h5: not an HDF5 file") and for
// an output directory that cannot be written. report.html and summary.json are written
// under a temporary name and renamed, so a half-written page is never left behind.
void generate_report(const std::vector<std::string>& run_files, const std::string& outdir, const ReportOptions& options);

// What a sweep row (mdem sweep, docs/sweep.md) takes from one run: the numbers of its
// summary.json. Written as summary.json (temporary name, renamed) when `summary_json` is not
// empty. Throws mdem::InputError naming the file for an unreadable run.h5.
struct RunDamage {
  std::string status;          // /meta status ("finished", "unstable: ...", "running")
  bool complete = false;
  double max_drift = 0.0;      // ratio; 0 without /series/top_displacement
  double residual_drift = 0.0;
  double damage_index = 0.0;
  double peak_base_shear = 0.0;  // N
  std::string damage_state;    // none | slight | moderate | severe | collapse
};
RunDamage run_damage(const std::string& run_file, const std::string& summary_json = "");

}  // namespace mdem::reports
