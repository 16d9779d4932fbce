// A synthetic record sweep for the sweep report's tests (and docs/img-report-sweep.png): records
// whose drift grows in proportion to the IM with a lognormal record-to-record factor, so that
// each damage state has a known lognormal capacity in IM.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

#include "reports/fragility.hpp"
#include "reports/sweep_table.hpp"

namespace mdem::reports::test {

// drift = 0.01·(IM / 0.3 g)·ε_r, ε_r = exp(0.4·Φ⁻¹((r + ½)/R)) for record r of R: a state whose
// drift limit is d is reached at IM = 0.3·(d/0.01)/ε_r, a lognormal in IM with median
// 0.3·d/0.01 g and β = 0.4 over infinitely many records. Limits: slight 0.001 (median 0.03 g,
// below every level: every run reaches it), moderate 0.005 (0.15 g), extensive 0.01 (0.3 g),
// collapse 0.03 (0.9 g). The run of record 3 at the highest level failed; that of record 5 at
// the highest level was unstable but had collapsed.
inline SweepTable synthetic_sweep(int records = 8) {
  SweepTable t;
  t.scenario = "scenarios/sweeps/synthetic.yaml";
  t.intensity_measure = "Sa(T1,5%)";
  t.im_unit = "g";
  t.period = 0.25;
  t.collapse_definition = "max drift > 3%";
  const double levels[] = {0.1, 0.2, 0.3, 0.45, 0.6, 0.8, 1.0, 1.25, 1.5};
  for (int r = 0; r < records; ++r) {
    const double eps = std::exp(0.4 * normal_quantile((r + 0.5) / records));
    char name[16];
    std::snprintf(name, sizeof name, "rec%02d", r + 1);
    for (double level : levels) {
      SweepRow row;
      row.record = name;
      row.im = level;
      row.level = level;
      row.seed = 1;
      const double drift = 0.01 * (level / 0.3) * eps;
      row.collapse = drift > 0.03;
      row.max_drift = row.collapse ? 0.08 : drift;
      row.residual_drift = 0.1 * row.max_drift;
      row.damage_index = std::min(1.0, 12.0 * row.max_drift);
      row.peak_base_shear = 2.0e5 * std::min(1.0, drift / 0.01);
      row.damage_state = row.collapse      ? "collapse"
                         : drift >= 0.01   ? "extensive"
                         : drift >= 0.005  ? "moderate"
                         : drift >= 0.001  ? "slight"
                                           : "none";
      row.status = "finished";
      row.wall_time = 150.0 + 10.0 * r;
      char run[64];
      std::snprintf(run, sizeof run, "runs/%s_l%.2f_s1/run.h5", name, level);
      row.run = run;
      if (level == 1.5 && r == 2) {
        row.status = "failed";
        row.collapse = false;
        row.damage_state = "";
      }
      if (level == 1.5 && r == 4) row.status = "unstable";
      t.rows.push_back(row);
    }
  }
  return t;
}

}  // namespace mdem::reports::test
