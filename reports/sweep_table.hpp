// The table of a record sweep (`mdem sweep`, issue 18): one row per run (record, intensity
// level, seed). `mdem sweep` writes it as DIR/sweep.h5 and DIR/sweep.csv after every finished
// run; `mdem report DIR/` reads it back for the IDA curves and the fragility fits
// (docs/sweep.md). Both files are written under a temporary name and renamed.
//
// sweep.h5:
//   /            attrs format ("mdem-sweep"), version (1), scenario, intensity_measure
//                ("PGA" | "Sa(T1,5%)"), im_unit ("g"), period (T₁ in s; 0 for PGA),
//                collapse_definition (e.g. "max drift > 10% or the collapse detector"), created
//   /runs/<column>  one element per row, in the order of the rows:
//                record, damage_state, status, run  (strings)
//                im, level, seed, max_drift, residual_drift, damage_index,
//                peak_base_shear, wall_time          (float64; seed as a whole number)
//                collapse                            (int64: 1 collapsed, 0 not)
//   Every dataset has attrs units and description.
// sweep.csv: the same columns, header line first, in the order of SweepRow's fields.
#pragma once
#include <string>
#include <vector>

namespace mdem::reports {

struct SweepRow {
  std::string record;          // the record's name (file stem)
  double im = 0.0;             // intensity measure of this run, in im_unit
  double level = 0.0;          // the level as asked (a scale factor or an IM value; see docs/sweep.md)
  int seed = 0;
  double max_drift = 0.0;      // peak |top drift| / height (ratio, not %)
  double residual_drift = 0.0; // |top drift| / height at the end (ratio)
  double damage_index = 0.0;   // as reports::summarize (fraction of broken pore-springs)
  double peak_base_shear = 0.0;  // N
  std::string damage_state;    // none | slight | moderate | extensive | collapse (reports/damage.hpp;
                               // its "severe" is read as extensive)
  bool collapse = false;       // by the sweep's collapse definition
  std::string status;          // finished | unstable | failed
  double wall_time = 0.0;      // s
  std::string run;             // run.h5 relative to the sweep folder, e.g. runs/elcentro_l0.50_s1/run.h5
};

struct SweepTable {
  std::string scenario;             // the sweep's scenario file as given
  std::string intensity_measure;    // "PGA" or "Sa(T1,5%)"
  std::string im_unit = "g";
  double period = 0.0;              // T₁ [s] for Sa; 0 for PGA
  std::string collapse_definition;
  std::vector<SweepRow> rows;
};

// Writes DIR/sweep.h5 and DIR/sweep.csv (temporary name + rename). Throws mdem::InputError on
// an unwritable folder.
void write_sweep_table(const std::string& dir, const SweepTable& table);

// Reads DIR/sweep.h5 (or a sweep.h5 path). Throws mdem::InputError naming the file for a file
// that is missing, not HDF5, not an mdem sweep (root attr format), newer than version 1, short
// of a column, has columns of unequal length, or a seed that is not a whole number.
SweepTable read_sweep_table(const std::string& dir_or_file);

}  // namespace mdem::reports
