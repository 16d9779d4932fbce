// One run's row numbers for `mdem sweep` (see report.hpp): the summary of `mdem report`, without
// its figures.
#include "reports/damage.hpp"
#include "reports/report.hpp"
#include "reports/report_parts.hpp"
#include "reports/run_file.hpp"

namespace mdem::reports {

RunDamage run_damage(const std::string& run_file, const std::string& summary_json_path) {
  const RunFile f(run_file);
  RunReport rep;
  rep.run = &f;
  rep.summary = summarize(f);
  const RunSummary& s = rep.summary;
  RunDamage d;
  d.status = f.meta().status;
  d.complete = f.meta().complete;
  d.max_drift = s.max_drift.value_or(0.0);
  d.residual_drift = s.residual_drift.value_or(0.0);
  d.damage_index = s.damage_index;
  d.peak_base_shear = s.peak_base_shear.value_or(0.0);
  d.damage_state = to_string(s.state);
  if (!summary_json_path.empty()) write_atomically(summary_json_path, summary_json({rep}));
  return d;
}

}  // namespace mdem::reports
