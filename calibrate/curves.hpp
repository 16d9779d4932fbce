// The virtual test curves of a calibration, as CSV (one long table) and HDF5 (docs/calibration.md,
// "Curves"), for reports and users' scripts.
#pragma once
#include <string>

#include "calibrate/calibrate.hpp"

namespace mdem::calibrate {

// Columns: test,seed,time,strain,gauge_strain,stress,lateral_strain,cracks_tension,cracks_shear
// (SI: s, -, -, Pa, -, counts); at most 400 samples per curve (every k-th, plus the peak and the
// last). Written to a temporary name, then renamed. Throws std::runtime_error.
void write_curves_csv(const std::string& path, const Calibration& c);

// /tests/<compression|tension>/seed_<k>/<column> datasets with the results as attributes, plus
// /target, /measured, /micro and /fit (attributes, /fit/log, /fit/ratio_ranges). Atomic as above.
void write_curves_h5(const std::string& path, const Calibration& c);

}  // namespace mdem::calibrate
