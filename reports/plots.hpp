// Time-series plots of a run with PLplot: ground motion, base shear, drift, hysteresis,
// cracks by cause, energies, response spectrum and (lab tests) stress–strain.
#pragma once
#include <string>
#include <vector>

#include "reports/damage.hpp"
#include "reports/run_file.hpp"

namespace mdem::reports {

struct PlotResult {
  std::string key;    // ground_acceleration, base_shear, drift, hysteresis, cracks, energy, spectrum, stress_strain
  std::string title;
  std::string png, svg;  // file names relative to the figure directory; empty when skipped
  std::string note;      // why it was skipped, or what was assumed
};

// True when PLplot has the cairo PNG driver (Debian package plplot-driver-cairo);
// otherwise `why` says what to install.
bool plplot_available(std::string& why);

// Writes <figdir>/<prefix><key>.png and .svg for each plot whose series is present and not
// all zero; the others come back with png empty and a note.
std::vector<PlotResult> make_plots(const RunFile& run, const RunSummary& summary, const std::string& figdir,
                                   const std::string& prefix);

// A line of a plot for callers outside this file (e.g. calibration curves). Colours: 1 black,
// 2 red, 3 blue, 4 green, 5 orange, 6 purple, 7 light grey.
// Non-finite points are left out. Only labelled series appear in the legend.
struct LineSeries {
  std::vector<double> x, y;
  std::string label;
  int colour = 1;
  int style = 1;         // PLplot line style: 1 solid, 2 short dashes, 3 long dashes
  double width = 1.6;
  bool points = false;   // markers (filled circles) at the points instead of a line
};
// Axes of plot_lines: log x (decades), fixed ranges (lo < hi; otherwise from the data), legend corner.
struct PlotAxes {
  bool log_x = false;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  bool legend_bottom_right = false;  // default: top left
};
// Writes <figdir>/<key>.png and .svg with these lines.
PlotResult plot_lines(const std::string& figdir, const std::string& key, const std::string& title,
                      const std::string& xlabel, const std::string& ylabel, const std::vector<LineSeries>& lines,
                      const PlotAxes& axes = {});

}  // namespace mdem::reports
