// Report of a calibration's curves file (<name>.curves.h5 from `mdem calibrate`).
#pragma once
#include <string>

namespace mdem::reports {

// True for a curves file of a calibration (groups /tests and /target, no /frames).
bool is_calibration_file(const std::string& path);
// Writes outdir/report.html, outdir/summary.json and outdir/figures/{compression,tension}_stress_strain.*:
// the virtual tests' curves per seed with the target strength marked, target against measured.
void generate_calibration_report(const std::string& path, const std::string& outdir);

}  // namespace mdem::reports
