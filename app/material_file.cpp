// material.yaml reader and writer, and the material for another thickness, size or packing
// (see material_file.hpp, docs/input-format.md "material.yaml", docs/calibration.md).
#include "app/material_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/input_ranges.hpp"
#include "app/yaml_reader.hpp"
#include "calibrate/elastic.hpp"

namespace mdem::app {
namespace {

using D = Dimension;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

MaterialProperties read_properties(const Node& n, bool measured) {
  if (!n.is_map()) n.fail("expected a map of properties");
  if (measured)
    n.allow_only({"youngs_modulus", "poisson_ratio", "compressive_strength", "tensile_strength", "strain_at_peak",
                  "fracture_energy", "youngs_modulus_std", "poisson_ratio_std", "compressive_strength_std",
                  "tensile_strength_std", "strain_at_peak_std", "fracture_energy_std", "tensile_modulus"});
  else
    n.allow_only({"youngs_modulus", "poisson_ratio", "compressive_strength", "tensile_strength", "strain_at_peak",
                  "fracture_energy"});
  MaterialProperties p;
  p.youngs_modulus = n["youngs_modulus"].quantity(D::pressure, ranges::youngs_modulus);
  // A target is a continuum's ν; a measured value is what the virtual gauge saw and is kept as
  // it was written (a lattice's lateral strain after cracking can give more than 0.5).
  p.poisson_ratio = measured ? n["poisson_ratio"].number(ranges::measured_poisson) : n["poisson_ratio"].number(ranges::poisson_ratio);
  p.compressive_strength = n["compressive_strength"].quantity(D::pressure, ranges::measured_strength);
  p.tensile_strength = n["tensile_strength"].quantity(D::pressure, ranges::measured_strength);
  if (auto v = n.optional("strain_at_peak")) p.strain_at_peak = v->quantity(D::dimensionless, ranges::strain);
  if (auto v = n.optional("fracture_energy")) p.fracture_energy = v->quantity(D::energy_per_area, ranges::fracture_energy);
  if (measured) {
    if (auto v = n.optional("fracture_energy_std")) p.fracture_energy_std = v->quantity(D::energy_per_area, ranges::fracture_energy);
    if (auto v = n.optional("youngs_modulus_std")) p.youngs_modulus_std = v->quantity(D::pressure, ranges::measured_modulus);
    if (auto v = n.optional("poisson_ratio_std")) p.poisson_ratio_std = v->number(ranges::measured_poisson_std);
    if (auto v = n.optional("compressive_strength_std")) p.compressive_strength_std = v->quantity(D::pressure, ranges::measured_strength);
    if (auto v = n.optional("tensile_strength_std")) p.tensile_strength_std = v->quantity(D::pressure, ranges::measured_strength);
    if (auto v = n.optional("strain_at_peak_std")) p.strain_at_peak_std = v->quantity(D::dimensionless, ranges::strain);
    if (auto v = n.optional("tensile_modulus")) p.tensile_modulus = v->quantity(D::pressure, ranges::measured_modulus);
  }
  return p;
}

void write_properties(std::ostream& out, const char* block, const MaterialProperties& p, bool measured) {
  out << block << ":\n"
      << "  youngs_modulus: " << num(p.youngs_modulus) << " Pa\n"
      << "  poisson_ratio: " << num(p.poisson_ratio) << "\n"
      << "  compressive_strength: " << num(p.compressive_strength) << " Pa"
      << (p.compressive_strength > 0.0 ? "" : "   # not a target: tension only") << "\n"
      << "  tensile_strength: " << num(p.tensile_strength) << " Pa\n";
  if (p.strain_at_peak > 0.0) out << "  strain_at_peak: " << num(p.strain_at_peak) << "\n";
  if (p.fracture_energy > 0.0) out << "  fracture_energy: " << num(p.fracture_energy) << " J/m2\n";
  if (measured) {
    if (p.fracture_energy > 0.0) out << "  fracture_energy_std: " << num(p.fracture_energy_std) << " J/m2\n";
    out << "  youngs_modulus_std: " << num(p.youngs_modulus_std) << " Pa\n"
        << "  poisson_ratio_std: " << num(p.poisson_ratio_std) << "\n"
        << "  compressive_strength_std: " << num(p.compressive_strength_std) << " Pa\n"
        << "  tensile_strength_std: " << num(p.tensile_strength_std) << " Pa\n";
    if (p.strain_at_peak > 0.0) out << "  strain_at_peak_std: " << num(p.strain_at_peak_std) << "\n";
    if (p.tensile_modulus > 0.0) out << "  tensile_modulus: " << num(p.tensile_modulus) << " Pa\n";
  }
}

MaterialProperties properties_of(const calibrate::Measured& m) {
  MaterialProperties p;
  p.youngs_modulus = m.youngs_modulus.mean;
  p.youngs_modulus_std = m.youngs_modulus.std;
  p.poisson_ratio = m.poisson_ratio.mean;
  p.poisson_ratio_std = m.poisson_ratio.std;
  p.compressive_strength = m.compressive_strength.mean;
  p.compressive_strength_std = m.compressive_strength.std;
  p.tensile_strength = m.tensile_strength.mean;
  p.tensile_strength_std = m.tensile_strength.std;
  p.strain_at_peak = m.strain_at_peak.mean;
  p.strain_at_peak_std = m.strain_at_peak.std;
  p.fracture_energy = m.fracture_energy.mean;
  p.fracture_energy_std = m.fracture_energy.std;
  p.tensile_modulus = m.tensile_modulus.mean;
  return p;
}

}  // namespace

solver::Material read_micro(const Node& micro, bool all_required) {
  micro.allow_only({"density", "packing_fraction", "kn_contact", "ks_contact", "kn_pore", "ks_pore", "alpha", "beta",
                    "cohesion", "softening_opening", "compression_peak_strain", "compression_shape", "pore_friction",
                    "contact_friction", "dashpot_ratio"});
  solver::Material mat;
  // Keys a calibration always writes; inline materials may leave them at solver::Material's defaults.
  auto strength = [&](const char* key) -> std::optional<Node> {
    return all_required ? std::optional<Node>(micro[key]) : micro.optional(key);
  };
  // The disc density ρ/φ: a little above the material's, within the range of mix.yaml.
  mat.density = micro["density"].quantity(D::density, ranges::disc_density);
  if (auto v = micro.optional("packing_fraction")) mat.packing_fraction = v->number(ranges::packing_fraction);
  mat.kn_contact = micro["kn_contact"].quantity(D::stiffness, ranges::contact_stiffness);
  mat.ks_contact = micro["ks_contact"].quantity(D::stiffness, ranges::contact_stiffness);
  mat.kn_pore = micro["kn_pore"].quantity(D::stiffness, ranges::pore_stiffness);
  mat.ks_pore = micro["ks_pore"].quantity(D::stiffness, ranges::contact_stiffness);
  if (auto v = strength("alpha")) mat.alpha = v->number(ranges::alpha);
  if (auto v = strength("beta")) mat.beta = v->number(ranges::beta);
  if (auto v = strength("cohesion")) mat.cohesion = v->quantity(D::force, ranges::cohesion);
  if (auto v = micro.optional("softening_opening")) mat.softening_opening = v->quantity(D::length, ranges::opening);
  if (auto v = micro.optional("compression_peak_strain")) mat.compression_peak_strain = v->number(ranges::compression_peak_strain);
  if (auto v = micro.optional("compression_shape")) mat.compression_shape = v->number(ranges::compression_shape);
  if (auto v = strength("pore_friction")) mat.pore_friction = v->number(ranges::friction);
  if (auto v = strength("contact_friction")) mat.contact_friction = v->number(ranges::friction);
  if (auto v = micro.optional("dashpot_ratio")) mat.dashpot_ratio = v->number(ranges::damping_ratio);
  return mat;
}

MaterialFile load_material_file(const std::string& path) {
  const Node root = Node::load_file(path);
  if (!root.is_map()) root.fail("expected a material file (docs/input-format.md, \"material.yaml\")");
  root.allow_only({"material", "micro", "calibrated_at", "derivation", "target", "measured", "fit", "curves"});
  MaterialFile m;
  if (auto v = root.optional("material")) m.name = v->text();

  m.micro = read_micro(root["micro"], true);

  const Node at = root["calibrated_at"];
  at.allow_only({"thickness", "mean_diameter", "min_diameter", "max_diameter", "packing", "plane", "specimen", "seeds"});
  m.thickness = at["thickness"].quantity(D::length, ranges::member_length);
  if (auto v = at.optional("mean_diameter")) m.mean_diameter = v->quantity(D::length, ranges::disc_diameter);
  if (auto v = at.optional("min_diameter")) m.min_diameter = v->quantity(D::length, ranges::disc_diameter);
  if (auto v = at.optional("max_diameter")) m.max_diameter = v->quantity(D::length, ranges::disc_diameter);
  if (auto v = at.optional("packing")) m.packing = v->choice({"random", "triangular", "any"});
  if (auto v = at.optional("plane")) m.plane = v->choice({"plane_stress", "plane_strain"});
  if (auto s = at.optional("specimen")) {
    s->allow_only({"width", "height"});
    m.specimen_width = (*s)["width"].quantity(D::length, ranges::member_length);
    m.specimen_height = (*s)["height"].quantity(D::length, ranges::member_length);
  }
  if (auto s = at.optional("seeds"))
    for (const Node& k : s->items()) {
      const int64_t v = k.integer(0, ranges::kMaxSeed);
      m.seeds.push_back(static_cast<uint64_t>(v));
    }

  if (auto d = root.optional("derivation")) {
    d->allow_only({"vp", "vs", "bond_density", "pore_share", "shear_ratio", "stiffness_scale", "strain_limit",
                   "cohesion_ratio", "crack_factor"});
    Derivation r;
    r.vp = (*d)["vp"].quantity(D::velocity, ranges::wave_speed);
    r.vs = (*d)["vs"].quantity(D::velocity, ranges::wave_speed);
    r.bond_density = (*d)["bond_density"].number(ranges::bond_density);
    r.pore_share = (*d)["pore_share"].number(ranges::pore_share);
    r.shear_ratio = (*d)["shear_ratio"].number(ranges::derived_ratio);
    r.stiffness_scale = (*d)["stiffness_scale"].number(ranges::stiffness_scale);
    r.strain_limit = (*d)["strain_limit"].number(ranges::strain_limit);
    r.cohesion_ratio = (*d)["cohesion_ratio"].number(ranges::derived_ratio);
    if (auto v = d->optional("crack_factor")) r.crack_factor = v->number(ranges::derived_ratio);
    m.derivation = r;
  }
  if (auto t = root.optional("target")) m.target = read_properties(*t, false);
  if (auto t = root.optional("measured")) m.measured = read_properties(*t, true);
  if (auto f = root.optional("fit")) {
    f->allow_only({"algorithm", "evaluations", "fit_evaluations", "simulations", "threads", "wall_time", "objective",
                   "reached", "strength_tolerance", "modulus_tolerance", "reachable_ratio", "rate_change_compression",
                   "rate_change_tension", "note"});
    FitRecord r;
    r.algorithm = (*f)["algorithm"].text();
    r.evaluations = static_cast<int>((*f)["evaluations"].integer(0, ranges::kMaxCount));
    r.wall_time = (*f)["wall_time"].quantity(D::time, ranges::wall_time);
    r.objective = (*f)["objective"].number(ranges::derived_ratio);
    if (auto v = f->optional("fit_evaluations")) r.fit_evaluations = static_cast<int>(v->integer(0, ranges::kMaxCount));
    if (auto v = f->optional("simulations")) r.simulations = static_cast<int>(v->integer(0, ranges::kMaxCount));
    if (auto v = f->optional("threads")) r.threads = static_cast<int>(v->integer(0, 1024));
    if (auto v = f->optional("reached")) r.reached = v->boolean();
    if (auto v = f->optional("strength_tolerance")) r.strength_tolerance = v->quantity(D::dimensionless, ranges::derived_ratio);
    if (auto v = f->optional("modulus_tolerance")) r.modulus_tolerance = v->quantity(D::dimensionless, ranges::derived_ratio);
    if (auto v = f->optional("reachable_ratio")) {
      v->allow_only({"low", "high"});
      r.reachable_ratio_low = (*v)["low"].number(ranges::derived_ratio);
      r.reachable_ratio_high = (*v)["high"].number(ranges::derived_ratio);
    }
    if (auto v = f->optional("rate_change_compression")) r.rate_change_compression = v->quantity(D::dimensionless, ranges::derived_ratio);
    if (auto v = f->optional("rate_change_tension")) r.rate_change_tension = v->quantity(D::dimensionless, ranges::derived_ratio);
    if (auto v = f->optional("note")) r.note = v->is_null() ? "" : v->text();
    m.fit = r;
  }
  if (auto c = root.optional("curves")) {
    if (!c->is_sequence()) c->fail("expected a list of file names");
    for (const Node& item : c->items()) m.curves.push_back(item.text());
  }
  return m;
}

void write_material_file(const std::string& path, const MaterialFile& m) {
  std::ostringstream out;
  out << "# mdem material: micro-parameters for `mdem run` (docs/input-format.md, \"material.yaml\";\n"
         "# derivation in docs/calibration.md). SI units.\n";
  out << "material: " << quoted(m.name) << "\n";
  const solver::Material& x = m.micro;
  out << "micro:\n"
      << "  density: " << num(x.density) << " kg/m3\n"
      << "  packing_fraction: " << num(x.packing_fraction) << "\n"
      << "  kn_contact: " << num(x.kn_contact) << " N/m\n"
      << "  ks_contact: " << num(x.ks_contact) << " N/m\n"
      << "  kn_pore: " << num(x.kn_pore) << " N/m\n"
      << "  ks_pore: " << num(x.ks_pore) << " N/m\n"
      << "  alpha: " << num(x.alpha) << "\n"
      << "  beta: " << num(x.beta) << "\n"
      << "  cohesion: " << num(x.cohesion) << " N\n"
      << "  softening_opening: " << num(x.softening_opening) << " m\n";
  if (x.compression_peak_strain > 0.0)
    out << "  compression_peak_strain: " << num(x.compression_peak_strain) << "\n"
        << "  compression_shape: " << num(x.compression_shape) << "\n";
  out
      << "  pore_friction: " << num(x.pore_friction) << "\n"
      << "  contact_friction: " << num(x.contact_friction) << "\n"
      << "  dashpot_ratio: " << num(x.dashpot_ratio) << "\n";
  out << "calibrated_at:\n  thickness: " << num(m.thickness) << " m\n";
  if (m.mean_diameter > 0) out << "  mean_diameter: " << num(m.mean_diameter) << " m\n";
  if (m.min_diameter > 0) out << "  min_diameter: " << num(m.min_diameter) << " m\n";
  if (m.max_diameter > 0) out << "  max_diameter: " << num(m.max_diameter) << " m\n";
  out << "  packing: " << m.packing << "\n  plane: " << m.plane << "\n";
  if (m.specimen_width > 0 && m.specimen_height > 0)
    out << "  specimen: {width: " << num(m.specimen_width) << " m, height: " << num(m.specimen_height) << " m}\n";
  if (!m.seeds.empty()) {
    out << "  seeds: [";
    for (std::size_t k = 0; k < m.seeds.size(); ++k) out << (k ? ", " : "") << m.seeds[k];
    out << "]\n";
  }
  if (m.derivation) {
    const Derivation& d = *m.derivation;
    out << "derivation:\n"
        << "  vp: " << num(d.vp) << " m/s\n"
        << "  vs: " << num(d.vs) << " m/s\n"
        << "  bond_density: " << num(d.bond_density) << "\n"
        << "  pore_share: " << num(d.pore_share) << "\n"
        << "  shear_ratio: " << num(d.shear_ratio) << "\n"
        << "  stiffness_scale: " << num(d.stiffness_scale) << "\n"
        << "  strain_limit: " << num(d.strain_limit) << "\n"
        << "  cohesion_ratio: " << num(d.cohesion_ratio) << "\n";
    if (d.crack_factor > 0.0) out << "  crack_factor: " << num(d.crack_factor) << "\n";
  }
  if (m.target) write_properties(out, "target", *m.target, false);
  if (m.measured) write_properties(out, "measured", *m.measured, true);
  if (m.fit) {
    const FitRecord& f = *m.fit;
    out << "fit:\n  algorithm: " << quoted(f.algorithm) << "\n  evaluations: " << f.evaluations
        << "\n  fit_evaluations: " << f.fit_evaluations << "\n  simulations: " << f.simulations
        << "\n  threads: " << f.threads << "\n  wall_time: " << num(f.wall_time) << " s\n  objective: " << num(f.objective)
        << "\n  reached: " << (f.reached ? "yes" : "no") << "\n  strength_tolerance: " << num(f.strength_tolerance)
        << "\n  modulus_tolerance: " << num(f.modulus_tolerance) << "\n";
    if (f.reachable_ratio_high > 0.0)
      out << "  reachable_ratio: {low: " << num(f.reachable_ratio_low) << ", high: " << num(f.reachable_ratio_high)
          << "}\n";
    out << "  rate_change_compression: " << num(f.rate_change_compression)
        << "\n  rate_change_tension: " << num(f.rate_change_tension) << "\n  note: " << quoted(f.note) << "\n";
  }
  if (!m.curves.empty()) {
    out << "curves:\n";
    for (const auto& c : m.curves) out << "  - " << quoted(c) << "\n";
  }
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp);
    f << out.str();
    if (!f) throw InputError(path + ": cannot write the material file (is the folder writable?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write the material file");
  }
}

solver::Material material_for(const MaterialFile& m, double thickness, double mean_diameter,
                              std::vector<std::string>* warnings) {
  solver::Material out = m.micro;
  const double ts = m.thickness > 0.0 && thickness > 0.0 ? thickness / m.thickness : 1.0;
  out.kn_pore *= ts;
  out.ks_pore *= ts;
  out.kn_contact *= ts;
  out.ks_contact *= ts;
  out.cohesion *= ts;
  if (m.mean_diameter > 0.0 && mean_diameter > 0.0) {
    const double ds = mean_diameter / m.mean_diameter;
    out.cohesion *= ds;
    if (warnings && std::abs(ds - 1.0) > 0.1) {
      char w[400];
      std::snprintf(w, sizeof w,
                    "calibrated at particle size %.3g mm, used at %.3g mm: cohesion scaled by %.3g; bonded-particle "
                    "strength depends on resolution, so recalibrate at this size (mdem calibrate with gravel of this "
                    "size) for quantitative strength",
                    m.mean_diameter * 1e3, mean_diameter * 1e3, ds);
      warnings->push_back(w);
    }
  }
  return out;
}

solver::Material material_for(const MaterialFile& m, double thickness, double mean_diameter,
                              const std::string& packing, std::vector<std::string>* warnings) {
  solver::Material out = material_for(m, thickness, mean_diameter, warnings);
  if (packing.empty() || packing == m.packing || m.packing == "any") return out;
  if (packing == "triangular" && m.target && m.derivation && mean_diameter > 0.0 && thickness > 0.0) {
    calibrate::ElasticInput in;
    in.youngs_modulus = m.target->youngs_modulus;
    in.poisson_ratio = m.target->poisson_ratio;
    in.density = m.micro.density;
    in.thickness = thickness;
    in.mean_diameter = mean_diameter;
    in.packing_fraction = calibrate::kLatticePackingFraction;
    in.plane = m.plane == "plane_strain" ? calibrate::PlaneMode::plane_strain : calibrate::PlaneMode::plane_stress;
    // Nearest neighbours at d, the next ones at √3·d: α ≥ √3 bonds both rings.
    in.bond_density = m.micro.alpha > std::sqrt(3.0) ? 4.0 * calibrate::kLatticeBondDensity
                                                     : calibrate::kLatticeBondDensity;
    in.touching_density = calibrate::kLatticeBondDensity;
    in.pore_share = m.derivation->pore_share;
    in.strain_limit = m.derivation->strain_limit;
    in.cohesion_ratio = m.derivation->cohesion_ratio;
    in.fracture_energy = m.target->fracture_energy;
    in.crack_strain = m.target->youngs_modulus > 0.0 ? m.target->tensile_strength / m.target->youngs_modulus : 0.0;
    in.crack_factor = m.derivation->crack_factor > 0.0 ? m.derivation->crack_factor : 1.0;
    in.alpha = m.micro.alpha;
    in.pore_friction = m.micro.pore_friction;
    in.contact_friction = m.micro.contact_friction;
    in.dashpot_ratio = m.micro.dashpot_ratio;
    try {
      out = calibrate::material_from_elastic(in);
    } catch (const std::invalid_argument&) {
      out.packing_fraction = calibrate::kLatticePackingFraction;  // ν beyond the lattice's reach: keep the springs
    }
  } else if (packing == "triangular") {
    out.packing_fraction = calibrate::kLatticePackingFraction;
  }
  if (warnings)
    warnings->push_back("calibrated on a " + m.packing + " packing, used on a " + packing +
                        " one: the springs follow E and ν, but strength and f'c/f_t differ between packings; "
                        "calibrate on this packing (mix.yaml gravel: {packing: " + packing +
                        ", ...}) for quantitative strength");
  return out;
}

MaterialFile material_file_from(const calibrate::Calibration& c, const CalibrationRecord& run,
                                std::vector<std::string> curves) {
  MaterialFile m;
  m.name = c.mix.name;
  m.micro = c.material;
  m.thickness = c.thickness;
  m.mean_diameter = c.mean_diameter;
  m.min_diameter = c.min_diameter;
  m.max_diameter = c.max_diameter;
  m.packing = c.mix.specimen.triangular ? "triangular" : "random";
  m.plane = calibrate::plane_mode_name(c.mix.plane);
  m.specimen_width = c.mix.specimen.width;
  m.specimen_height = c.mix.specimen.height;
  m.seeds = c.mix.seeds;
  Derivation d;
  d.vp = c.elastic.waves.vp;
  d.vs = c.elastic.waves.vs;
  d.bond_density = c.elastic.effective_density;
  d.pore_share = c.mix.pore_share;
  d.shear_ratio = c.elastic.shear_ratio;
  d.stiffness_scale = c.elastic.stiffness_scale;
  d.strain_limit = c.strain_limit;
  d.cohesion_ratio = c.cohesion_ratio;
  d.crack_factor = c.material.softening_opening > 0.0 ? c.crack_factor : 0.0;
  m.derivation = d;
  MaterialProperties t;
  t.youngs_modulus = c.mix.youngs_modulus;
  t.poisson_ratio = c.mix.poisson_ratio;
  t.compressive_strength = c.mix.compressive_strength;
  t.tensile_strength = c.mix.tensile_strength;
  t.strain_at_peak = c.mix.strain_at_peak;
  t.fracture_energy = c.mix.fracture_energy;
  m.target = t;
  m.measured = properties_of(c.measured);
  if (c.tension_only) {
    m.measured->compressive_strength = 0.0;
    m.measured->compressive_strength_std = 0.0;
  }
  FitRecord f;
  f.algorithm = c.algorithm;
  f.evaluations = c.evaluations;
  f.fit_evaluations = c.fit_evaluations;
  f.simulations = c.simulations;
  f.threads = run.threads;
  f.wall_time = c.wall_time;
  f.objective = c.objective;
  f.note = c.note;
  f.reached = c.reached;
  f.strength_tolerance = run.strength_tolerance;
  f.modulus_tolerance = run.modulus_tolerance;
  for (const calibrate::RatioRange& r : c.ratio_ranges) {
    if (f.reachable_ratio_high == 0.0 || r.low < f.reachable_ratio_low) f.reachable_ratio_low = r.low;
    f.reachable_ratio_high = std::max(f.reachable_ratio_high, r.high);
  }
  f.rate_change_compression = c.rate_change_compression;
  f.rate_change_tension = c.rate_change_tension;
  m.fit = f;
  m.curves = std::move(curves);
  return m;
}

}  // namespace mdem::app
