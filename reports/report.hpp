// `mdem report`: one or more run.h5 files → report.html, summary.json, figures/ (docs/report.md).
#pragma once
#include <string>
#include <vector>

namespace mdem::reports {

struct ReportOptions {
  std::vector<double> stage_times;  // s; empty: automatic stages (first crack, 1%, 5%, 20% broken, end)
  bool pdf = true;                  // also write report.pdf (cairo)
  bool animation = true;            // crack progression GIF when ffmpeg is on PATH
};

// Writes outdir/report.html, outdir/summary.json, outdir/figures/*.png|svg (and
// report.pdf, figures/*cracks.gif). All inputs are opened and checked before anything is
// written. Throws mdem::InputError with a one-line message naming the file for unreadable
// input ("run.h5: missing dataset /frames/bond_state", "x.h5: not an HDF5 file") and for
// an output directory that cannot be written. report.html and summary.json are written
// under a temporary name and renamed, so a half-written page is never left behind.
void generate_report(const std::vector<std::string>& run_files, const std::string& outdir, const ReportOptions& options);

}  // namespace mdem::reports
