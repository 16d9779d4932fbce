// Damage per division, drift and damage states from one run.h5.
#include "reports/damage.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

namespace mdem::reports {

const char* to_string(DamageState s) {
  switch (s) {
    case DamageState::none: return "none";
    case DamageState::slight: return "slight";
    case DamageState::moderate: return "moderate";
    case DamageState::severe: return "severe";
    case DamageState::collapse: return "collapse";
  }
  return "none";
}

DamageState classify(double value, const std::array<double, 4>& upper) {
  for (std::size_t k = 0; k < upper.size(); ++k)
    if (value < upper[k]) return static_cast<DamageState>(k);
  return DamageState::collapse;
}

double cell_area(double radius) { return 4.0 * radius * radius * std::numbers::sqrt3 / 2.0; }

Extent free_disc_extent(const RunFile& run) {
  const auto& r = run.radius();
  const auto& p = run.initial_position();
  const auto& sup = run.support();
  bool any_free = std::any_of(sup.begin(), sup.end(), [](int32_t s) { return s == 0; });
  Extent e;
  bool first = true;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (any_free && sup[i] != 0) continue;
    const double x = p[2 * i], z = p[2 * i + 1];
    if (first) {
      e = {x - r[i], x + r[i], z - r[i], z + r[i]};
      first = false;
    } else {
      e.x_min = std::min(e.x_min, x - r[i]);
      e.x_max = std::max(e.x_max, x + r[i]);
      e.z_min = std::min(e.z_min, z - r[i]);
      e.z_max = std::max(e.z_max, z + r[i]);
    }
  }
  return e;
}

RunSummary summarize(const RunFile& run) {
  RunSummary s;
  const RunMeta& m = run.meta();
  s.file = run.path();
  s.scenario_name = m.scenario_name;
  s.label = !m.scenario_name.empty() ? m.scenario_name : std::filesystem::path(run.path()).stem().string();
  s.status = m.status;
  s.complete = m.complete;
  s.steps = m.steps;
  s.dt = m.dt;
  s.end_time = m.end_time;
  s.particles = run.particle_count();
  s.bonds = run.bond_count();
  s.frames = run.frame_count();
  s.lost_discs = run.meta().lost.size();
  if (!run.frame_times().empty()) s.time_reached = run.frame_times().back();
  if (!run.series_time().empty()) s.time_reached = std::max(s.time_reached, run.series_time().back());

  const std::size_t D = run.division_count();
  s.divisions.resize(D);
  for (std::size_t d = 0; d < D; ++d) s.divisions[d].name = run.division_names()[d];
  for (std::size_t i = 0; i < run.particle_count(); ++i) {
    DivisionDamage& dd = s.divisions[static_cast<std::size_t>(run.particle_division()[i])];
    dd.particles += 1;
    dd.area += cell_area(run.radius()[i]);
  }
  std::vector<std::size_t> support_discs(D, 0);
  for (std::size_t i = 0; i < run.particle_count(); ++i)
    if (run.support()[i] != 0) support_discs[static_cast<std::size_t>(run.particle_division()[i])] += 1;
  for (int32_t d : run.bond_division()) s.divisions[static_cast<std::size_t>(d)].bonds += 1;

  // A bond breaks once; should a writer repeat a row, the first one decides the cause.
  const CrackEvents& c = run.cracks();
  std::vector<uint8_t> seen(run.bond_count(), 0);
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto b = static_cast<std::size_t>(c.bond[k]);
    if (seen[b]) continue;
    seen[b] = 1;
    DivisionDamage& dd = s.divisions[static_cast<std::size_t>(run.bond_division()[b])];
    if (c.cause[k] == 1) {
      dd.cracks_tension += 1;
      s.cracks_tension += 1;
    } else if (c.cause[k] == 2) {
      dd.cracks_shear += 1;
      s.cracks_shear += 1;
    }
  }
  for (std::size_t d = 0; d < D; ++d) {
    DivisionDamage& dd = s.divisions[d];
    dd.support = dd.bonds == 0 || (dd.particles > 0 && support_discs[d] == dd.particles);
    const double broken = static_cast<double>(dd.cracks_tension + dd.cracks_shear);
    dd.damage_index = dd.bonds ? broken / static_cast<double>(dd.bonds) : 0.0;
    dd.crack_density = dd.area > 0 ? broken / dd.area : 0.0;
    dd.state = classify(dd.damage_index, damage_thresholds.damage_index);
    s.area += dd.area;
  }
  const double broken = static_cast<double>(s.cracks_tension + s.cracks_shear);
  s.damage_index = s.bonds ? broken / static_cast<double>(s.bonds) : 0.0;
  s.crack_density = s.area > 0 ? broken / s.area : 0.0;

  const Extent e = free_disc_extent(run);
  s.structure_height = e.height();
  s.structure_width = e.width();

  if (run.has_series("top_displacement") && s.structure_height > 0) {
    const std::vector<double> u = run.series("top_displacement");
    if (!u.empty()) {
      double peak = 0;
      for (double v : u) peak = std::max(peak, std::abs(v));
      const std::size_t n_last = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(0.05 * u.size())));
      double sum = 0;
      for (std::size_t k = u.size() - n_last; k < u.size(); ++k) sum += u[k];
      s.max_drift = peak / s.structure_height;
      s.peak_top_displacement = peak;
      s.residual_drift = std::abs(sum / static_cast<double>(n_last)) / s.structure_height;
    }
  }
  if (run.has_series("base_shear")) {
    const std::vector<double> v = run.series("base_shear");
    if (!v.empty()) {
      double peak = 0;
      for (double x : v) peak = std::max(peak, std::abs(x));
      s.peak_base_shear = peak;
    }
  }

  if (run.meta().actuator_height > 0 && run.has_series("actuator_force") && run.has_series("actuator_displacement")) {
    const std::vector<double> f = run.series("actuator_force"), u = run.series("actuator_displacement");
    const std::vector<double> ke = run.has_series("kinetic_energy") ? run.series("kinetic_energy") : std::vector<double>{};
    RunSummary::Pushover p;
    p.height = run.meta().actuator_height;
    double reach = 0.0;
    bool quasi = true;
    for (std::size_t k = 0; k < std::min(f.size(), u.size()); ++k) {
      if (quasi && k < ke.size() && ke[k] > 1000.0) quasi = false;
      if (quasi) p.quasi_static_drift = std::max(p.quasi_static_drift, u[k] / p.height);
      if (u[k] <= reach) continue;
      reach = u[k];
      p.drift.push_back(u[k] / p.height);
      p.force.push_back(f[k]);
    }
    if (!p.drift.empty()) {
      const auto top = static_cast<std::size_t>(std::max_element(p.force.begin(), p.force.end()) - p.force.begin());
      p.peak_force = p.force[top];
      p.peak_drift = p.drift[top];
      for (std::size_t k = 0; k <= top; ++k)
        if (p.force[k] >= 0.75 * p.peak_force) {
          const double d0 = k > 0 ? p.drift[k - 1] : 0.0, f0 = k > 0 ? p.force[k - 1] : 0.0;
          const double d75 = d0 + (p.drift[k] - d0) * (0.75 * p.peak_force - f0) / std::max(p.force[k] - f0, 1e-30);
          p.yield_drift = d75 / 0.75;
          break;
        }
      p.ultimate_drift = p.drift.back();
      for (std::size_t k = top; k < p.drift.size(); ++k)
        if (p.force[k] < 0.8 * p.peak_force) {
          p.ultimate_drift = p.drift[k];
          p.ultimate_reached = true;
          break;
        }
      p.strength_loss = p.peak_force > 0 ? 1.0 - p.force.back() / p.peak_force : 0.0;
      s.pushover = std::move(p);
    }
  }

  if (run.has_series("fracture_work")) {
    const std::vector<double> w = run.series("fracture_work");
    if (!w.empty()) s.fracture_work = w.back();
  }
  if (run.has_series("crushing_work")) {  // physics version 6 on
    const std::vector<double> w = run.series("crushing_work");
    if (!w.empty()) s.crushing_work = w.back();
  }

  s.state_by_index = classify(s.damage_index, damage_thresholds.damage_index);
  s.state = s.state_by_index;
  if (s.max_drift) {
    s.state_by_drift = classify(*s.max_drift, damage_thresholds.drift);
    s.state = std::max(s.state, *s.state_by_drift);
  }
  return s;
}

}  // namespace mdem::reports
