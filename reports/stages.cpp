// Stage selection: frames at crack milestones or at the user's times.
#include "reports/stages.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace mdem::reports {

std::vector<std::size_t> broken_per_frame(const RunFile& run) {
  std::vector<std::size_t> out(run.frame_count(), 0);
  for (std::size_t f = 0; f < run.frame_count(); ++f) {
    const std::vector<uint8_t> s = run.frame_bond_state(f);
    out[f] = static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](uint8_t v) { return v != 0; }));
  }
  return out;
}

std::vector<Stage> choose_stages(const RunFile& run, const std::vector<double>& user_times,
                                 const std::vector<std::size_t>& broken) {
  const std::vector<double>& t = run.frame_times();
  const std::size_t F = t.size();
  std::map<std::size_t, std::vector<std::string>> chosen;  // frame → labels, ordered by frame
  if (F == 0) return {};

  if (user_times.empty()) {
    const double M = static_cast<double>(run.bond_count());
    struct Milestone {
      std::size_t need;
      std::string label;
    };
    std::vector<Milestone> milestones = {{1, "first crack"}};
    for (double frac : {0.01, 0.05, 0.20}) {
      std::ostringstream label;
      label << frac * 100 << "% broken";
      milestones.push_back({std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(frac * M))), label.str()});
    }
    for (const Milestone& ms : milestones) {
      for (std::size_t f = 0; f < F; ++f)
        if (broken[f] >= ms.need) {
          chosen[f].push_back(ms.label);
          break;
        }
    }
    chosen[F - 1].push_back("end");
  } else {
    for (double want : user_times) {
      std::size_t best = 0;
      for (std::size_t f = 1; f < F; ++f)
        if (std::abs(t[f] - want) < std::abs(t[best] - want)) best = f;
      std::ostringstream label;
      label << "t = " << want << " s";
      chosen[best].push_back(label.str());
    }
  }

  std::vector<Stage> out;
  for (const auto& [f, labels] : chosen) {
    Stage s;
    s.frame = f;
    s.time = t[f];
    s.broken = broken[f];
    for (std::size_t k = 0; k < labels.size(); ++k) s.label += (k ? ", " : "") + labels[k];
    out.push_back(s);
  }
  return out;
}

}  // namespace mdem::reports
