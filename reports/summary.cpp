// summary.json: the run's damage numbers for scripts (keys documented in docs/report.md).
#include <set>

#include "reports/json.hpp"
#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

Json run_json(const RunSummary& s, bool with_schema) {
  Json j = Json::object();
  if (with_schema) j["schema"] = "mdem-summary/1";
  j["file"] = s.file;
  j["scenario_name"] = s.scenario_name;
  j["status"] = s.status;
  j["complete"] = s.complete;
  j["steps"] = static_cast<long long>(s.steps);
  j["dt"] = s.dt;
  j["end_time"] = s.end_time;
  j["time_reached"] = s.time_reached;
  j["particles"] = s.particles;
  j["bonds"] = s.bonds;
  j["frames"] = s.frames;
  j["cracks"] = {{"tension", s.cracks_tension}, {"shear", s.cracks_shear}, {"total", s.cracks_tension + s.cracks_shear}};
  j["lost_discs"] = s.lost_discs;
  j["damage_index"] = s.damage_index;
  j["area"] = s.area;
  j["crack_density"] = s.crack_density;
  j["structure_height"] = s.structure_height;
  j["structure_width"] = s.structure_width;
  j["max_drift"] = number_or_null(s.max_drift);
  j["residual_drift"] = number_or_null(s.residual_drift);
  j["peak_base_shear"] = number_or_null(s.peak_base_shear);
  j["peak_top_displacement"] = number_or_null(s.peak_top_displacement);
  j["fracture_work"] = number_or_null(s.fracture_work);
  j["crushing_work"] = number_or_null(s.crushing_work);
  if (s.pushover) {
    const auto& p = *s.pushover;
    j["pushover"] = {{"height", p.height}, {"peak_force", p.peak_force}, {"peak_drift", p.peak_drift},
                     {"yield_drift", p.yield_drift}, {"ultimate_drift", p.ultimate_drift},
                     {"ultimate_reached", p.ultimate_reached}, {"strength_loss", p.strength_loss},
                     {"quasi_static_drift", p.quasi_static_drift}};
  }
  j["damage_state"] = to_string(s.state);
  j["damage_state_by_index"] = to_string(s.state_by_index);
  j["damage_state_by_drift"] = s.state_by_drift ? Json(to_string(*s.state_by_drift)) : Json(nullptr);
  Json& divisions = j["divisions"] = Json::object();
  std::set<std::string> used;
  for (const DivisionDamage& d : s.divisions) {
    // Keys must be unique; a repeated division name gets "#2", "#3", ...
    std::string name = d.name;
    for (int k = 2; used.count(name); ++k) name = d.name + "#" + std::to_string(k);
    used.insert(name);
    divisions[name] = {{"particles", d.particles},
                       {"bonds", d.bonds},
                       {"damage_index", d.damage_index},
                       {"cracks_tension", d.cracks_tension},
                       {"cracks_shear", d.cracks_shear},
                       {"area", d.area},
                       {"crack_density", d.crack_density},
                       {"damage_state", to_string(d.state)},
                       {"support", d.support}};
  }
  return j;
}

}  // namespace

std::string summary_json(const std::vector<RunReport>& runs) {
  if (runs.size() == 1) return to_json_text(run_json(runs[0].summary, true));
  Json j = {{"schema", "mdem-summary/1"}, {"runs", Json::array()}};
  for (const RunReport& r : runs) j["runs"].push_back(run_json(r.summary, false));
  return to_json_text(j);
}

}  // namespace mdem::reports
