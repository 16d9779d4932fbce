// summary.json: the run's damage numbers for scripts (keys documented in docs/report.md).
#include <set>

#include "reports/json.hpp"
#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

void write_run(JsonWriter& w, const RunSummary& s, bool with_schema) {
  w.begin_object();
  if (with_schema) w.key("schema").value("mdem-summary/1");
  w.key("file").value(s.file);
  w.key("scenario_name").value(s.scenario_name);
  w.key("status").value(s.status);
  w.key("complete").value(s.complete);
  w.key("steps").value(static_cast<long long>(s.steps));
  w.key("dt").value(s.dt);
  w.key("end_time").value(s.end_time);
  w.key("time_reached").value(s.time_reached);
  w.key("particles").value(s.particles);
  w.key("bonds").value(s.bonds);
  w.key("frames").value(s.frames);
  w.key("cracks").begin_object();
  w.key("tension").value(s.cracks_tension);
  w.key("shear").value(s.cracks_shear);
  w.key("total").value(s.cracks_tension + s.cracks_shear);
  w.end_object();
  w.key("damage_index").value(s.damage_index);
  w.key("area").value(s.area);
  w.key("crack_density").value(s.crack_density);
  w.key("structure_height").value(s.structure_height);
  w.key("structure_width").value(s.structure_width);
  w.key("max_drift").value(s.max_drift);
  w.key("residual_drift").value(s.residual_drift);
  w.key("peak_base_shear").value(s.peak_base_shear);
  w.key("damage_state").value(to_string(s.state));
  w.key("damage_state_by_index").value(to_string(s.state_by_index));
  if (s.state_by_drift)
    w.key("damage_state_by_drift").value(to_string(*s.state_by_drift));
  else
    w.key("damage_state_by_drift").null();
  w.key("divisions").begin_object();
  std::set<std::string> used;
  for (const DivisionDamage& d : s.divisions) {
    // Keys must be unique; a repeated division name gets "#2", "#3", ...
    std::string name = d.name;
    for (int k = 2; used.count(name); ++k) name = d.name + "#" + std::to_string(k);
    used.insert(name);
    w.key(name).begin_object();
    w.key("particles").value(d.particles);
    w.key("bonds").value(d.bonds);
    w.key("damage_index").value(d.damage_index);
    w.key("cracks_tension").value(d.cracks_tension);
    w.key("cracks_shear").value(d.cracks_shear);
    w.key("area").value(d.area);
    w.key("crack_density").value(d.crack_density);
    w.key("damage_state").value(to_string(d.state));
    w.end_object();
  }
  w.end_object();
  w.end_object();
}

}  // namespace

std::string summary_json(const std::vector<RunReport>& runs) {
  JsonWriter w;
  if (runs.size() == 1) {
    write_run(w, runs[0].summary, true);
  } else {
    w.begin_object();
    w.key("schema").value("mdem-summary/1");
    w.key("runs").begin_array();
    for (const RunReport& r : runs) write_run(w, r.summary, false);
    w.end_array();
    w.end_object();
  }
  return w.str();
}

}  // namespace mdem::reports
