// Curves of the virtual tests as CSV and HDF5 (see curves.hpp).
#include "calibrate/curves.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "h5/file.hpp"

namespace mdem::calibrate {
namespace {

std::string temporary_for(const std::string& path) { return path + ".tmp"; }

void commit(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path);
  }
}

// The samples written: every k-th so that a curve has at most kMaxPoints, and always the peak
// and the last one (the tests sample far more densely, to resolve the peak).
constexpr std::size_t kMaxPoints = 400;

std::vector<std::size_t> kept(const LabCurve& c) {
  const std::size_t n = c.stress.size();
  std::vector<std::size_t> out;
  if (n == 0) return out;
  const std::size_t stride = (n + kMaxPoints - 1) / kMaxPoints;
  std::size_t peak = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (c.stress[k] > c.stress[peak]) peak = k;
  for (std::size_t k = 0; k < n; ++k)
    if (k % stride == 0 || k == peak || k + 1 == n) out.push_back(k);
  return out;
}

template <typename T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<std::size_t>& idx) {
  std::vector<T> out;
  out.reserve(idx.size());
  for (std::size_t k : idx) out.push_back(v[k]);
  return out;
}

}  // namespace

void write_curves_csv(const std::string& path, const Calibration& c) {
  const std::string tmp = temporary_for(path);
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write " + path + " (is the folder writable?)");
    f << "test,seed,time,strain,gauge_strain,stress,lateral_strain,cracks_tension,cracks_shear\n";
    char line[256];
    for (const SeedTests& t : c.tests) {
      for (const LabResult* r : {&t.compression, &t.tension}) {
        const LabCurve& k = r->curve;
        for (std::size_t i : kept(k)) {
          std::snprintf(line, sizeof line, "%s,%llu,%.9e,%.9e,%.9e,%.9e,%.9e,%lld,%lld\n", lab_test_name(r->kind),
                        static_cast<unsigned long long>(t.seed), k.time[i], k.strain[i], k.gauge_strain[i],
                        k.stress[i], k.lateral_strain[i], static_cast<long long>(k.cracks_tension[i]),
                        static_cast<long long>(k.cracks_shear[i]));
          f << line;
        }
      }
    }
    if (!f) throw std::runtime_error("cannot write " + path);
  }
  commit(tmp, path);
}

void write_curves_h5(const std::string& path, const Calibration& c) {
  const std::string tmp = temporary_for(path);
  {
    h5::File f(tmp);
    f.attr("/", "name", c.mix.name);
    f.attr("/", "version", std::string(MDEM_VERSION));
    f.attr("/", "plane", std::string(plane_mode_name(c.mix.plane)));
    auto props = [&](const std::string& g, double E, double nu, double fc, double ft, double ep) {
      f.group(g);
      f.attr(g, "youngs_modulus", E);
      f.attr(g, "poisson_ratio", nu);
      f.attr(g, "compressive_strength", fc);
      f.attr(g, "tensile_strength", ft);
      f.attr(g, "strain_at_peak", ep);
    };
    props("/target", c.mix.youngs_modulus, c.mix.poisson_ratio, c.mix.compressive_strength, c.mix.tensile_strength,
          c.mix.strain_at_peak);
    const Measured& m = c.measured;
    props("/measured", m.youngs_modulus.mean, m.poisson_ratio.mean, m.compressive_strength.mean,
          m.tensile_strength.mean, m.strain_at_peak.mean);
    f.attr("/measured", "youngs_modulus_std", m.youngs_modulus.std);
    f.attr("/measured", "poisson_ratio_std", m.poisson_ratio.std);
    f.attr("/measured", "compressive_strength_std", m.compressive_strength.std);
    f.attr("/measured", "tensile_strength_std", m.tensile_strength.std);
    f.attr("/measured", "strain_at_peak_std", m.strain_at_peak.std);
    f.attr("/measured", "tensile_modulus", m.tensile_modulus.mean);
    f.group("/micro");
    const solver::Material& mm = c.material;
    for (const auto& [k, v] : {std::pair{"density", mm.density}, {"packing_fraction", mm.packing_fraction},
                               {"kn_contact", mm.kn_contact}, {"ks_contact", mm.ks_contact}, {"kn_pore", mm.kn_pore},
                               {"ks_pore", mm.ks_pore}, {"alpha", mm.alpha}, {"beta", mm.beta},
                               {"cohesion", mm.cohesion}, {"pore_friction", mm.pore_friction},
                               {"contact_friction", mm.contact_friction}, {"dashpot_ratio", mm.dashpot_ratio},
                               {"thickness", c.thickness}, {"mean_diameter", c.mean_diameter}})
      f.attr("/micro", k, v);
    f.group("/fit");
    f.attr("/fit", "algorithm", c.algorithm);
    f.attr("/fit", "evaluations", static_cast<int64_t>(c.evaluations));
    f.attr("/fit", "simulations", static_cast<int64_t>(c.simulations));
    f.attr("/fit", "wall_time", c.wall_time);
    f.attr("/fit", "objective", c.objective);
    f.attr("/fit", "reached", static_cast<int64_t>(c.reached ? 1 : 0));
    f.attr("/fit", "note", c.note);
    f.attr("/fit", "rate_change_compression", c.rate_change_compression);
    f.attr("/fit", "rate_change_tension", c.rate_change_tension);
    if (!c.log.empty()) f.write_strings("/fit/log", c.log);
    if (!c.ratio_ranges.empty()) {
      f.group("/fit/ratio_ranges");
      std::vector<double> a, lo, hi, klo, khi;
      for (const RatioRange& r : c.ratio_ranges) {
        a.push_back(r.alpha);
        lo.push_back(r.low);
        hi.push_back(r.high);
        klo.push_back(r.kappa_low);
        khi.push_back(r.kappa_high);
      }
      f.write("/fit/ratio_ranges/alpha", a);
      f.write("/fit/ratio_ranges/cohesion_ratio_low", klo);
      f.write("/fit/ratio_ranges/cohesion_ratio_high", khi);
      f.write("/fit/ratio_ranges/low", lo);
      f.write("/fit/ratio_ranges/high", hi);
    }
    f.group("/tests");
    for (const char* kind : {"compression", "tension"}) f.group(std::string("/tests/") + kind);
    for (const SeedTests& t : c.tests) {
      for (const LabResult* r : {&t.compression, &t.tension}) {
        if (r->curve.stress.empty()) continue;
        const std::string g = std::string("/tests/") + lab_test_name(r->kind) + "/seed_" + std::to_string(t.seed);
        f.group(g);
        const LabCurve& k = r->curve;
        const std::vector<std::size_t> idx = kept(k);
        f.write(g + "/time", pick(k.time, idx));
        f.write(g + "/strain", pick(k.strain, idx));
        f.write(g + "/gauge_strain", pick(k.gauge_strain, idx));
        f.write(g + "/stress", pick(k.stress, idx));
        f.write(g + "/lateral_strain", pick(k.lateral_strain, idx));
        f.write(g + "/cracks_tension", pick(k.cracks_tension, idx));
        f.write(g + "/cracks_shear", pick(k.cracks_shear, idx));
        f.attr(g, "seed", static_cast<int64_t>(t.seed));
        f.attr(g, "peak_stress", r->peak_stress);
        f.attr(g, "strain_at_peak", r->strain_at_peak);
        f.attr(g, "youngs_modulus", r->youngs_modulus);
        f.attr(g, "poisson_ratio", r->poisson_ratio);
        f.attr(g, "dt", r->dt);
        f.attr(g, "steps", r->steps);
        f.attr(g, "discs", r->discs);
        f.attr(g, "bonds", r->bonds);
      }
    }
    f.close();
  }
  commit(tmp, path);
}

}  // namespace mdem::calibrate
