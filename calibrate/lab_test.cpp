// Virtual compression and tension tests (see lab_test.hpp).
#include "calibrate/lab_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/simulation.hpp"
#include "structures/measure.hpp"
#include "structures/templates.hpp"

namespace mdem::calibrate {

const char* lab_test_name(LabTestKind k) { return k == LabTestKind::tension ? "tension" : "compression"; }

double quasi_static_strain_rate(double peak_strain, double height, double vp, double transits) {
  return peak_strain * vp / (transits * height);
}

namespace {

// Linear interpolation of y at the first point where x rises through level (x is the stress).
bool first_crossing(const std::vector<double>& s, const std::vector<double>& y, std::size_t last, double level,
                    double& out) {
  for (std::size_t k = 1; k <= last && k < s.size(); ++k) {
    if (s[k - 1] < level && s[k] >= level) {
      const double w = (level - s[k - 1]) / (s[k] - s[k - 1]);
      out = y[k - 1] + w * (y[k] - y[k - 1]);
      return true;
    }
  }
  return false;
}

}  // namespace

LabSpecimen make_lab_specimen(const SpecimenGeometry& g, uint64_t seed) {
  structures::SpecimenSpec spec;
  spec.width = g.width;
  spec.height = g.height;
  spec.thickness = g.thickness;
  if (g.triangular) {
    spec.packing = structures::PackingSpec::triangular_lattice(g.diameter);
  } else {
    spec.packing.kind = structures::PackingKind::random;
    spec.packing.sizes = g.sizes;
    spec.packing.diameter = g.sizes.mean();
  }
  spec.platen_rows = 1;
  spec.grip_faces = false;  // gripped below, after the disc sizes are counted
  LabSpecimen s;
  s.assembly = structures::make_specimen(spec, seed);
  s.seed = seed;
  solver::Assembly& a = s.assembly;
  double dmax = 0.0, dmin = 1e300, dsum = 0.0;
  int64_t n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.support[k] != 0) continue;
    dmax = std::max(dmax, 2.0 * a.radius[k]);
    dmin = std::min(dmin, 2.0 * a.radius[k]);
    dsum += 2.0 * a.radius[k];
    ++n;
  }
  if (n == 0) throw std::invalid_argument("make_lab_specimen: the packing is empty");
  const structures::SpecimenGrip grip = structures::grip_specimen_faces(a);
  for (std::size_t k = 0; k < a.size(); ++k) s.free_discs += a.support[k] == 0;
  s.width = g.width;
  s.height = grip.free_length;
  s.mean_diameter = dsum / static_cast<double>(n);
  s.min_diameter = dmin;
  s.max_diameter = dmax;
  const double m = dmax;  // window away from the faces, where the packing is not bulk-like
  s.packing_fraction = structures::packing_fraction(a, {m, m, g.width - m, g.height - m});
  return s;
}

void analyse_curve(LabResult& r) {
  const LabCurve& c = r.curve;
  if (c.stress.empty()) return;
  const auto it = std::max_element(c.stress.begin(), c.stress.end());
  const auto ip = static_cast<std::size_t>(it - c.stress.begin());
  r.peak_stress = *it;
  r.strain_at_peak = c.strain[ip];
  if (!(r.peak_stress > 0.0)) return;
  const std::vector<double>& gauge = c.gauge_strain.size() == c.stress.size() ? c.gauge_strain : c.strain;
  double e10 = 0, e40 = 0, l10 = 0, l40 = 0;
  if (first_crossing(c.stress, gauge, ip, 0.1 * r.peak_stress, e10) &&
      first_crossing(c.stress, gauge, ip, 0.4 * r.peak_stress, e40) &&
      first_crossing(c.stress, c.lateral_strain, ip, 0.1 * r.peak_stress, l10) &&
      first_crossing(c.stress, c.lateral_strain, ip, 0.4 * r.peak_stress, l40) && e40 > e10) {
    r.youngs_modulus = 0.3 * r.peak_stress / (e40 - e10);
    // Compression: lateral expansion as the axial strain grows; tension: contraction.
    const double lateral = r.kind == LabTestKind::compression ? l40 - l10 : l10 - l40;
    r.poisson_ratio = lateral / (e40 - e10);
  }
}

LabResult run_lab_test(const LabSpecimen& lab, const solver::Material& material, LabTestKind kind,
                       const LabSettings& ls) {
  const solver::Assembly& specimen = lab.assembly;
  const double width = lab.width, height = lab.height;
  if (!(ls.strain_rate > 0.0)) throw std::invalid_argument("run_lab_test: strain_rate must be positive");
  const auto t0 = std::chrono::steady_clock::now();
  solver::Model model;
  model.name = std::string("virtual ") + lab_test_name(kind) + " test";
  model.assembly = specimen;
  solver::Material m = material;
  m.dashpot_ratio = std::max(m.dashpot_ratio, ls.dashpot_ratio);
  model.materials.assign(specimen.division_names.size(), m);
  model.loads.gravity = 0.0;
  model.loads.supports.resize(specimen.support_names.size());
  const double v = 0.5 * ls.strain_rate * height;  // each platen
  const double sign = kind == LabTestKind::compression ? 1.0 : -1.0;
  int found = 0;
  for (std::size_t g = 0; g < specimen.support_names.size(); ++g) {
    solver::SupportMotion& s = model.loads.supports[g];
    if (specimen.support_names[g] == "platen_top") {
      s.kind = solver::SupportMotion::Kind::constant_velocity;
      s.vz = -sign * v;
      ++found;
    } else if (specimen.support_names[g] == "platen_bottom") {
      s.kind = solver::SupportMotion::Kind::constant_velocity;
      s.vz = sign * v;
      ++found;
    }
  }
  if (found != 2) throw std::invalid_argument("run_lab_test: the specimen needs support groups platen_top and platen_bottom");
  model.settings.threads = std::max(1, ls.threads);
  model.settings.bounds_margin = 2.0;

  solver::Simulation sim(std::move(model));
  LabResult r;
  r.kind = kind;
  r.dt = sim.dt();
  r.discs = static_cast<int64_t>(sim.discs().size());
  r.bonds = static_cast<int64_t>(sim.bonds().size());
  const double strain_per_step = ls.strain_rate * r.dt;
  const double sample = ls.sample_strain > 0.0 ? ls.sample_strain : 20.0 * strain_per_step;
  const auto every = std::max<int64_t>(1, static_cast<int64_t>(std::llround(sample / strain_per_step)));
  const auto max_steps = static_cast<int64_t>(std::ceil(ls.max_strain / strain_per_step));
  const double area = width * specimen.thickness;

  // Gauge: mean height of the free discs in two bands, at 1/4 and 3/4 of the free length.
  double zlo = 1e300, zhi = -1e300;
  for (std::size_t k = 0; k < specimen.size(); ++k)
    if (specimen.support[k] == 0) { zlo = std::min(zlo, specimen.z[k]); zhi = std::max(zhi, specimen.z[k]); }
  std::vector<int32_t> gauge_lo, gauge_hi;
  const double span = zhi - zlo;
  for (std::size_t k = 0; k < specimen.size(); ++k) {
    if (specimen.support[k] != 0) continue;
    const double f = (specimen.z[k] - zlo) / span;
    if (f > 0.2 && f < 0.3) gauge_lo.push_back(static_cast<int32_t>(k));
    if (f > 0.7 && f < 0.8) gauge_hi.push_back(static_cast<int32_t>(k));
  }
  auto mean_z = [&](const std::vector<int32_t>& ids, auto z_of) {
    double sum = 0.0;
    for (int32_t k : ids) sum += z_of(static_cast<std::size_t>(k));
    return ids.empty() ? 0.0 : sum / static_cast<double>(ids.size());
  };
  auto z0 = [&](std::size_t k) { return specimen.z[k]; };
  auto z_now = [&](std::size_t k) { return sim.discs().kin[k].z; };
  const double gauge_length = mean_z(gauge_hi, z0) - mean_z(gauge_lo, z0);

  double peak = 0.0, peak_strain = 0.0;
  auto record = [&]() {
    const solver::Observables o = sim.observe();
    const double strain = sign * o.platen_displacement / height;
    const double stress = sign * o.platen_force / area;
    r.curve.time.push_back(o.time);
    r.curve.strain.push_back(strain);
    const double now = mean_z(gauge_hi, z_now) - mean_z(gauge_lo, z_now);
    r.curve.gauge_strain.push_back(gauge_length > 0.0 ? sign * (gauge_length - now) / gauge_length : strain);
    r.curve.stress.push_back(stress);
    r.curve.lateral_strain.push_back(o.lateral_strain);
    r.curve.cracks_tension.push_back(o.cracks_tension);
    r.curve.cracks_shear.push_back(o.cracks_shear);
    r.cracks_tension = o.cracks_tension;
    r.cracks_shear = o.cracks_shear;
    if (stress > peak) {
      peak = stress;
      peak_strain = strain;
    }
    return stress;
  };
  record();
  for (int64_t k = 1; k <= max_steps; ++k) {
    if (!sim.step()) {
      r.failure = sim.instability();
      break;
    }
    if (k % every != 0) continue;
    const double stress = record();
    // Past the peak: a clear drop, or well beyond the peak strain (small specimens can stiffen
    // again on their grips once cracked; that second rise is not the material's strength).
    const bool dropped = stress < ls.stop_fraction * peak;
    const bool beyond = peak_strain > 0.0 && r.curve.strain.back() > ls.stop_strain * peak_strain && stress < peak;
    if (peak > 0.0 && r.curve.stress.size() > 10 && (dropped || beyond)) {
      r.peak_passed = true;
      if (!(ls.tail_fraction > 0.0)) break;
      if (stress < ls.tail_fraction * peak) {
        r.tail_reached = true;
        break;
      }
    }
  }
  r.steps = sim.steps();
  analyse_curve(r);
  if (r.tail_reached) {
    double work = 0.0;  // ∫σ dε, trapezoids; × the free length: per ligament area
    for (std::size_t k = 1; k < r.curve.strain.size(); ++k)
      work += 0.5 * (r.curve.stress[k] + r.curve.stress[k - 1]) * (r.curve.strain[k] - r.curve.strain[k - 1]);
    r.fracture_energy = work * height;
  }
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace mdem::calibrate
