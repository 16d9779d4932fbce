// scenario.yaml reader (see scenario.hpp and docs/input-format.md).
#include "app/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "app/input_ranges.hpp"
#include "app/material_cache.hpp"
#include "app/material_file.hpp"
#include "app/mix_file.hpp"
#include "app/yaml_reader.hpp"
#include "mdem/constants.hpp"
#include "records/records.hpp"
#include "structures/templates.hpp"

namespace mdem::app {
namespace {

using D = Dimension;
constexpr double steel_density = 7850.0;  // [kg/m³], EN 1991-1-1 table A.4

// Where a material comes from. Files are read when first needed: for the default packing (a
// structure without `packing.kind` is packed the way its material was calibrated), or when a
// division uses the material.
struct MaterialSource {
  enum class Kind { file, inline_micro, mix };
  explicit MaterialSource(Node n) : node(std::move(n)) {}
  Node node;  // materials.<key>
  bool loaded = false;
  Kind kind = Kind::inline_micro;
  MaterialFile file;           // Kind::file
  std::string path;            // Kind::file and Kind::mix: the file it names
  calibrate::Mix mix;          // Kind::mix
  double stiffness_scale = 1.0;

  // Steel: fitted to its yield strength in tension only (docs/input-format.md, "Materials").
  bool tension_only() const {
    if (kind == Kind::mix) return mix.compressive_strength <= 0.0;
    return kind == Kind::file && file.target && file.target->compressive_strength <= 0.0;
  }

  // A path to a material.yaml or a mix.yaml, or an inline map of micro-parameters; a path may
  // be a map {file: ..., stiffness_scale: k} to scale the springs (steel = 15 × concrete).
  void load() {
    if (loaded) return;
    loaded = true;
    std::optional<Node> f;
    if (node.is_scalar()) {
      f = node;
    } else if (node.has("file")) {
      node.allow_only({"file", "stiffness_scale"});
      f = node["file"];
      if (auto v = node.optional("stiffness_scale")) stiffness_scale = v->number(ranges::stiffness_scale);
    }
    if (!f) return;  // inline micro-parameters, read once the thickness is known
    path = f->resolve_path(f->text());
    // At the scenario's key: "file not found" at the missing file's own name says not who asked.
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
      f->fail("material file not found: " + path + " (paths are relative to this file's folder)");
    const Node root = Node::load_file(path);
    if (root.is_map() && !root.has("micro") && root.has("youngs_modulus")) {
      kind = Kind::mix;
      mix = load_mix_file(path);
    } else {
      kind = Kind::file;
      file = load_material_file(path);
    }
  }
};

structures::SizeDistribution scaled(structures::SizeDistribution d, double s) {
  d.min_diameter *= s;
  d.max_diameter *= s;
  for (double& g : d.grading_diameter) g *= s;
  return d;
}

// The packing a material was calibrated on, at mean diameter d: its lattice, or its grading
// scaled by d / (the calibration's mean diameter). Inline materials (and files that do not
// record their sizes) have none.
std::optional<structures::PackingSpec> calibrated_packing(const MaterialSource& src, double d) {
  if (src.kind == MaterialSource::Kind::mix) {
    if (src.mix.specimen.triangular) return structures::PackingSpec::triangular_lattice(d);
    structures::PackingSpec p = structures::PackingSpec::random_sizes(d, d);
    p.sizes = scaled(src.mix.specimen.sizes, d / src.mix.specimen.sizes.mean());
    p.diameter = d;
    return p;
  }
  if (src.kind != MaterialSource::Kind::file) return std::nullopt;
  const MaterialFile& m = src.file;
  if (m.packing == "triangular") return structures::PackingSpec::triangular_lattice(d);
  if (m.packing != "random" || !(m.mean_diameter > 0.0 && m.min_diameter > 0.0 && m.max_diameter > 0.0))
    return std::nullopt;
  structures::PackingSpec p = structures::PackingSpec::random_sizes(d * m.min_diameter / m.mean_diameter,
                                                                    d * m.max_diameter / m.mean_diameter);
  p.diameter = d;
  return p;
}

bool same_packing(const structures::PackingSpec& a, const structures::PackingSpec& b) {
  const auto near = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y)); };
  if (a.kind != b.kind) return false;
  if (a.kind == structures::PackingKind::triangular) return near(a.diameter, b.diameter);
  if (!near(a.sizes.min_diameter, b.sizes.min_diameter) || !near(a.sizes.max_diameter, b.sizes.max_diameter) ||
      a.sizes.grading_diameter.size() != b.sizes.grading_diameter.size())
    return false;
  for (std::size_t k = 0; k < a.sizes.grading_diameter.size(); ++k)
    if (!near(a.sizes.grading_diameter[k], b.sizes.grading_diameter[k]) ||
        !near(a.sizes.grading_passing[k], b.sizes.grading_passing[k]))
      return false;
  return true;
}

// `kind` given: a lattice of `diameter`, or random `min_diameter`..`max_diameter`. `kind` absent:
// the packing the structure's materials were calibrated on (steel and inline materials aside),
// at mean diameter `diameter`. *mean_diameter: the member's disc size the materials scale to.
structures::PackingSpec read_packing(const Node& n, std::vector<MaterialSource>& sources, double* mean_diameter) {
  n.allow_only({"kind", "diameter", "min_diameter", "max_diameter"});
  structures::PackingSpec p;
  if (!n.has("kind")) {
    if (n.has("min_diameter") || n.has("max_diameter"))
      n.fail("expected `kind: random` with min_diameter/max_diameter, or only `diameter` (the packing the material "
             "was calibrated on, scaled to that mean diameter)");
    const Node dn = n["diameter"];
    const double d = dn.quantity(D::length, ranges::disc_diameter);
    std::optional<structures::PackingSpec> found;
    const MaterialSource* from = nullptr;
    for (MaterialSource& src : sources) {
      src.load();
      if (src.tension_only()) continue;
      std::optional<structures::PackingSpec> q = calibrated_packing(src, d);
      if (!q) continue;
      if (found && !same_packing(*found, *q))
        n.fail("expected `kind` and sizes: " + from->node.path() + " and " + src.node.path() +
               " were calibrated on different packings, so there is no one default packing");
      if (!found) from = &src;
      found = q;
    }
    if (!found)
      n.fail("expected `kind: triangular` or `kind: random` with min_diameter and max_diameter: no material of this "
             "structure records the packing it was calibrated on (inline materials do not)");
    *mean_diameter = d;
    return *found;
  }
  const std::string kind = n["kind"].choice({"triangular", "random"});
  if (kind == "triangular") {
    p = structures::PackingSpec::triangular_lattice(n["diameter"].quantity(D::length, ranges::disc_diameter));
  } else {
    const double dmin = n["min_diameter"].quantity(D::length, ranges::disc_diameter);
    const double dmax = n["max_diameter"].quantity(D::length, ranges::disc_diameter);
    if (dmax < dmin) n["max_diameter"].fail("expected max_diameter ≥ min_diameter");
    p = structures::PackingSpec::random_sizes(dmin, dmax);
  }
  *mean_diameter = p.typical();
  return p;
}

structures::GroundSpec read_ground(const std::optional<Node>& n) {
  structures::GroundSpec g;
  if (!n) return g;
  n->allow_only({"rows", "margin", "diameter"});
  if (auto v = n->optional("rows")) {
    const int64_t rows = v->integer(1, 10);
    g.rows = static_cast<int>(rows);
  }
  if (auto v = n->optional("margin")) g.margin = v->quantity(D::length, ranges::offset_length);
  if (auto v = n->optional("diameter")) g.diameter = v->quantity(D::length, ranges::disc_diameter);
  return g;
}

template <typename T>
void set_length(const Node& s, const char* key, T& field) {
  if (auto v = s.optional(key)) field = v->quantity(D::length, ranges::member_length);
}

// The bars of an RC template (structure.rebars; docs/method.md, "Reinforcement"): their
// diameter, how many run side by side in one layer of the slice, and the steel grade. They become
// the steel area and law of the rebar division's springs (solver/laws/steel_bar.hpp).
struct SteelGrade {
  std::string name = "B500B";
  double modulus = 200e9, yield = 500e6, ultimate = 540e6, rupture_strain = 0.05;  // EN 1992-1-1 annex C, class B
};
struct Reinforcement {
  bool built = false;          // the template made bars (rc_pier)
  double bar_diameter = 0.020; // [m]
  double per_layer = 0.0;      // bars of one layer within the slice thickness; 0: thickness / spacing
  double spacing = 0.150;      // [m] out of plane, when per_layer is not given
  int layers = 2;              // bar lines across the width (rebars.count)
  double width = 0.0, thickness = 0.0, link = 0.0;  // member width and thickness; rebar disc spacing [m]
  SteelGrade steel;
  double bars_in_slice() const { return per_layer > 0.0 ? per_layer : thickness / spacing; }
  double area_per_layer() const { return bars_in_slice() * 0.25 * 3.141592653589793 * bar_diameter * bar_diameter; }
  double ratio() const { return layers * area_per_layer() / (width * thickness); }
  // Stirrups (structure.stirrups): `legs` legs of Ø`stirrup_diameter` across the width every
  // `stirrup_spacing` up the height. They are built as lines of rebar discs every
  // `stirrup_lines`: the least multiple of the spacing that is at least 1.75 disc sizes, so that
  // concrete is left between two lines; each line carries the steel of the stirrups it stands
  // for.
  double stirrup_diameter = 0.010, stirrup_legs = 2.0, stirrup_spacing = 0.100, stirrup_lines = 0.0;  // 0: none
  SteelGrade stirrup_steel;
  double stirrups_per_line() const { return stirrup_legs * stirrup_lines / stirrup_spacing; }
  double stirrup_ratio() const {
    return stirrup_legs * 0.25 * 3.141592653589793 * stirrup_diameter * stirrup_diameter / (thickness * stirrup_spacing);
  }
};

SteelGrade read_steel(const Node& n) {
  SteelGrade g;
  if (n.is_scalar()) {
    const std::string w = n.choice({"B500B", "B500C", "B500A"});
    g.name = w;
    if (w == "B500A") { g.ultimate = 1.05 * g.yield; g.rupture_strain = 0.025; }
    if (w == "B500C") { g.ultimate = 1.15 * g.yield; g.rupture_strain = 0.075; }
    return g;
  }
  n.allow_only({"E", "f_y", "f_u", "eps_u"});
  g.name = "user-given";
  g.modulus = n["E"].quantity(D::pressure, ranges::steel_modulus);
  g.yield = n["f_y"].quantity(D::pressure, ranges::strength);
  g.ultimate = n["f_u"].quantity(D::pressure, ranges::strength);
  if (g.ultimate < g.yield) n["f_u"].fail("expected f_u ≥ f_y (" + n["f_y"].text() + ")");
  g.rupture_strain = n["eps_u"].number(ranges::rupture_strain);
  if (g.rupture_strain <= g.yield / g.modulus || g.rupture_strain >= 1.0)
    n["eps_u"].fail("expected a strain between the yield strain f_y/E (" + std::to_string(g.yield / g.modulus) + ") and 1");
  return g;
}

// The disc-count bound (ranges::check_disc_count) before a template allocates: the structure's
// bounding box with its ground rows and margins, at the smallest disc of its packing or ground,
// blamed on that diameter's key.
void check_structure_discs(const Node& s, double width, double height, const structures::PackingSpec& p,
                           const structures::GroundSpec* ground) {
  double d = p.kind == structures::PackingKind::triangular ? p.diameter : p.sizes.min_diameter;
  const Node pk = s["packing"];
  std::optional<Node> at(pk);
  if (pk.has("min_diameter")) at.emplace(pk["min_diameter"]);
  else if (pk.has("diameter")) at.emplace(pk["diameter"]);
  if (ground) {
    const double dg = ground->diameter > 0.0 ? ground->diameter : p.typical();
    width += 2.0 * ground->margin;
    height += ground->rows * dg;
    if (dg < d) {
      d = dg;
      if (s.has("ground") && s["ground"].has("diameter")) at.emplace(s["ground"]["diameter"]);
    }
  }
  ranges::check_disc_count(*at, width, height, d);
}

solver::Assembly read_structure(const Node& s, uint64_t seed, std::vector<MaterialSource>& sources,
                                double* mean_diameter, structures::PackingSpec* packing_spec, Reinforcement* bars) {
  const std::string kind = s["template"].choice({"specimen", "frame", "wall", "framed_wall", "rc_pier", "block"});
  const auto packing = [&] {
    *packing_spec = read_packing(s["packing"], sources, mean_diameter);
    return *packing_spec;
  };
  if (kind == "specimen") {
    s.allow_only({"template", "width", "height", "thickness", "packing", "platen_rows", "grip_faces"});
    structures::SpecimenSpec spec;
    set_length(s, "width", spec.width);
    set_length(s, "height", spec.height);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    if (auto v = s.optional("platen_rows")) {
      const int64_t rows = v->integer(1, 10);
      spec.platen_rows = static_cast<int>(rows);
    }
    if (auto v = s.optional("grip_faces")) spec.grip_faces = v->boolean();
    check_structure_discs(s, spec.width, spec.height + 2.0 * spec.platen_rows * spec.packing.typical(), spec.packing,
                          nullptr);
    return structures::make_specimen(spec, seed);
  }
  if (kind == "frame") {
    s.allow_only({"template", "span", "height", "column_width", "beam_depth", "footing_height", "footing_overhang",
                  "thickness", "packing", "ground"});
    structures::FrameSpec spec;
    set_length(s, "span", spec.span);
    set_length(s, "height", spec.height);
    set_length(s, "column_width", spec.column_width);
    set_length(s, "beam_depth", spec.beam_depth);
    if (auto v = s.optional("footing_height")) spec.footing_height = v->quantity(D::length, ranges::offset_length);
    if (auto v = s.optional("footing_overhang")) spec.footing_overhang = v->quantity(D::length, ranges::offset_length);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    spec.ground = read_ground(s.optional("ground"));
    check_structure_discs(s, spec.span + 2.0 * spec.footing_overhang, spec.height + spec.footing_height, spec.packing,
                          &spec.ground);
    return structures::make_frame(spec, seed);
  }
  if (kind == "wall") {
    s.allow_only({"template", "width", "height", "thickness", "packing", "ground"});
    structures::WallSpec spec;
    set_length(s, "width", spec.width);
    set_length(s, "height", spec.height);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    spec.ground = read_ground(s.optional("ground"));
    check_structure_discs(s, spec.width, spec.height, spec.packing, &spec.ground);
    return structures::make_wall(spec, seed);
  }
  if (kind == "framed_wall") {
    s.allow_only({"template", "span", "height", "column_width", "beam_depth", "thickness", "packing", "ground",
                  "wall_frame_joint"});
    structures::FramedWallSpec spec;
    set_length(s, "span", spec.span);
    set_length(s, "height", spec.height);
    set_length(s, "column_width", spec.column_width);
    set_length(s, "beam_depth", spec.beam_depth);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    spec.ground = read_ground(s.optional("ground"));
    if (auto v = s.optional("wall_frame_joint"))
      spec.wall_frame_joint = v->choice({"none", "bonded"}) == "none" ? solver::JointKind::none : solver::JointKind::bonded;
    check_structure_discs(s, spec.span, spec.height, spec.packing, &spec.ground);
    return structures::make_framed_wall(spec, seed);
  }
  if (kind == "rc_pier") {
    s.allow_only({"template", "width", "height", "thickness", "packing", "rebars", "stirrups", "ground"});
    structures::RcPierSpec spec;
    set_length(s, "width", spec.width);
    set_length(s, "height", spec.height);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    if (auto r = s.optional("rebars")) {
      r->allow_only({"length", "count", "cover", "diameter", "anchored", "bar_diameter", "bars_per_layer", "spacing",
                     "steel"});
      if (auto v = r->optional("bar_diameter")) bars->bar_diameter = v->quantity(D::length, ranges::bar_diameter);
      if (r->has("bars_per_layer") && r->has("spacing")) (*r)["spacing"].fail("expected bars_per_layer or spacing, not both");
      if (auto v = r->optional("bars_per_layer")) bars->per_layer = v->number(ranges::bars_per_layer);
      if (auto v = r->optional("spacing")) bars->spacing = v->quantity(D::length, ranges::bar_spacing);
      if (auto v = r->optional("steel")) bars->steel = read_steel(*v);
      if (auto v = r->optional("length")) spec.rebars.length = structures::rebar_length_from(v->choice({"long", "short"}), v->path());
      if (auto v = r->optional("count")) {
        const int64_t c = v->integer(1, 50);
        spec.rebars.count = static_cast<int>(c);
      }
      if (auto v = r->optional("cover")) {
        spec.rebars.cover = v->quantity(D::length, ranges::member_length);
        // Here, at the key and in metres: structures/ knows neither the file nor the unit written.
        if (spec.rebars.cover >= 0.5 * spec.width)
          v->fail(fmt::format("expected less than half the width ({:g} m), got {}", 0.5 * spec.width, v->text()));
      }
      if (auto v = r->optional("diameter")) spec.rebars.diameter = v->quantity(D::length, ranges::disc_diameter);
      if (auto v = r->optional("anchored")) spec.rebars.anchored = v->boolean();
    }
    const double link = spec.rebars.diameter > 0.0 ? spec.rebars.diameter : packing_spec->typical();
    if (auto st = s.optional("stirrups")) {
      st->allow_only({"bar_diameter", "legs", "spacing", "steel"});
      if (auto v = st->optional("bar_diameter")) bars->stirrup_diameter = v->quantity(D::length, ranges::bar_diameter);
      if (auto v = st->optional("legs")) bars->stirrup_legs = v->number(ranges::bars_per_layer);
      if (auto v = st->optional("spacing")) bars->stirrup_spacing = v->quantity(D::length, ranges::bar_spacing);
      if (auto v = st->optional("steel")) bars->stirrup_steel = read_steel(*v);
      if (!(bars->stirrup_legs > 0.0)) (*st)["legs"].fail("expected at least one leg");
      if (spec.rebars.count < 2) (*st).fail("expected at least 2 bar lines (rebars.count) for the stirrups to hook around");
      bars->stirrup_lines = bars->stirrup_spacing * std::max(1.0, std::ceil(1.75 * link / bars->stirrup_spacing));
      if (!(bars->stirrup_lines < spec.height - link))
        (st->has("spacing") ? (*st)["spacing"] : *st)
            .fail(fmt::format("expected a spacing that leaves at least one stirrup line below the top of the {:g} m pier "
                              "(lines every {:g} m at this disc size)", spec.height, bars->stirrup_lines));
      spec.rebars.stirrup_lines = bars->stirrup_lines;
    }
    spec.ground = read_ground(s.optional("ground"));
    check_structure_discs(s, spec.width, spec.height, spec.packing, &spec.ground);
    solver::Assembly a = structures::make_rc_pier(spec, seed);
    bars->built = true;
    bars->layers = spec.rebars.count;
    bars->width = spec.width;
    bars->thickness = spec.thickness;
    bars->link = link;
    const double steel = bars->area_per_layer();
    if (steel >= 0.5 * bars->link * spec.thickness)
      s["rebars"].fail("expected bars that fit in their discs: " + std::to_string(steel * 1e6) + " mm² of steel per layer in a " +
                       std::to_string(bars->link * 1e3) + " mm disc of a " + std::to_string(spec.thickness) + " m slice");
    return a;
  }
  // block: the benchmark lattice (nx × nz equal discs) on ground rows or between platens.
  s.allow_only({"template", "nx", "nz", "diameter", "thickness", "support"});
  const int64_t nx = s["nx"].integer(1, 10'000'000), nz = s["nz"].integer(1, 10'000'000);
  // At most 10^7 discs (docs/performance.md: far beyond what runs in a day), checked before
  // the lattice is allocated.
  if (static_cast<double>(nx) * static_cast<double>(nz) > ranges::kMaxDiscs)
    s["nz"].fail(fmt::format("expected at most {:g} discs in the block, got {} x {}", ranges::kMaxDiscs, nx, nz));
  const double d = s["diameter"].quantity(D::length, ranges::disc_diameter);
  structures::BlockSupport support = structures::BlockSupport::ground;
  if (auto v = s.optional("support")) {
    const std::string w = v->choice({"none", "ground", "platens"});
    support = w == "none" ? structures::BlockSupport::none
              : w == "ground" ? structures::BlockSupport::ground : structures::BlockSupport::platens;
  }
  solver::Assembly a = structures::triangular_block(nx, nz, d, support);
  if (auto v = s.optional("thickness")) a.thickness = v->quantity(D::length, ranges::member_length);
  *mean_diameter = d;
  *packing_spec = structures::PackingSpec::triangular_lattice(d);
  return a;
}

// Inline micro-parameters (the keys of material.yaml's `micro:` block).
MaterialFile read_inline_material(const Node& n, double thickness) {
  MaterialFile m;
  m.name = n.path();
  m.thickness = thickness;
  m.packing = "any";  // given for this structure: used as written
  m.micro = read_micro(n, false);
  return m;
}

const char* kind_name(structures::PackingKind k) {
  return k == structures::PackingKind::triangular ? "triangular" : "random";
}

// How a mix would be calibrated on this packing (the fix named in a packing mismatch).
std::string gravel_for(const structures::PackingSpec& p) {
  char buf[160];
  if (p.kind == structures::PackingKind::triangular)
    std::snprintf(buf, sizeof buf, "gravel: {packing: triangular, diameter: %.4g mm}", p.diameter * 1e3);
  else
    std::snprintf(buf, sizeof buf, "gravel: {min_diameter: %.4g mm, max_diameter: %.4g mm}", p.sizes.smallest() * 1e3,
                  p.sizes.largest() * 1e3);
  return buf;
}

// The solver material of one source for a structure of thickness t, member disc size
// mean_diameter and packing `packing`.
// One line on what a material is: its macroscopic properties as measured in its own virtual
// tests (else its targets), and what it was calibrated on; /divisions/properties, the report.
std::string describe_material(const MaterialFile& file, MaterialSource::Kind kind) {
  if (kind == MaterialSource::Kind::inline_micro) return "micro-parameters given inline (no macroscopic properties)";
  const std::optional<MaterialProperties>& p = file.measured ? file.measured : file.target;
  std::string s = file.name.empty() ? std::string("(unnamed)") : file.name;
  char buf[320];
  if (p) {
    std::snprintf(buf, sizeof buf, ": E %.3g GPa, nu %.2f", p->youngs_modulus / 1e9, p->poisson_ratio);
    s += buf;
    if (p->compressive_strength > 0) s += (std::snprintf(buf, sizeof buf, ", f'c %.3g MPa", p->compressive_strength / 1e6), buf);
    if (p->tensile_strength > 0) s += (std::snprintf(buf, sizeof buf, ", f_t %.3g MPa", p->tensile_strength / 1e6), buf);
    if (p->strain_at_peak > 0) s += (std::snprintf(buf, sizeof buf, ", strain at peak %.3g permil", p->strain_at_peak * 1e3), buf);
    if (p->fracture_energy > 0) s += (std::snprintf(buf, sizeof buf, ", G_f %.3g J/m2", p->fracture_energy), buf);
    s += file.measured ? " (measured in its virtual tests)" : " (targets)";
  }
  std::snprintf(buf, sizeof buf, "; rho %.4g kg/m3; calibrated on a %s packing", file.micro.density, file.packing.c_str());
  s += buf;
  if (file.mean_diameter > 0) s += (std::snprintf(buf, sizeof buf, " of %.3g mm mean disc diameter", file.mean_diameter * 1e3), buf);
  return s;
}

solver::Material read_material(MaterialSource& src, double thickness, double mean_diameter,
                               const structures::PackingSpec& packing, const ScenarioOptions& options,
                               std::vector<std::string>* warnings, std::string* described) {
  src.load();
  const Node& n = src.node;
  const std::string kind = kind_name(packing.kind);
  MaterialFile file;
  double used_diameter = mean_diameter;
  if (src.kind == MaterialSource::Kind::inline_micro) {
    file = read_inline_material(n, thickness);
  } else if (src.kind == MaterialSource::Kind::mix) {
    // Calibrated on this very packing and disc size: nothing to adapt but the thickness.
    const CachedMaterial c = cached_mix_material(src.path, packing, options.cache_dir, options.calibration_threads,
                                                 options.note);
    file = c.file;
    used_diameter = file.mean_diameter;
  } else {
    file = src.file;
    // A member is built from the packing its material was calibrated on; steel (a bar is a chain
    // of discs in any packing, fitted in tension only) is adapted to the lattice with a warning.
    if (file.packing != "any" && file.packing != kind && !src.tension_only() && !options.allow_uncalibrated) {
      const Node where = n.is_scalar() ? n : n["file"];
      where.fail("expected a material calibrated on a " + kind + " packing (structure.packing), got " + where.text() +
                 ", calibrated on a " + file.packing + " packing (its calibrated_at.packing); calibrate the mix on " +
                 "this packing (mix.yaml " + gravel_for(packing) + ", then mdem calibrate), give the mix.yaml here " +
                 "to calibrate it on the fly, or run with --allow-uncalibrated");
    }
  }
  *described = describe_material(file, src.kind);
  std::vector<std::string> w;
  solver::Material m = material_for(file, thickness, used_diameter, kind, &w);
  for (auto& s : w) warnings->push_back(n.path() + ": " + s);
  m.kn_pore *= src.stiffness_scale;
  m.ks_pore *= src.stiffness_scale;
  m.kn_contact *= src.stiffness_scale;
  m.ks_contact *= src.stiffness_scale;
  return m;
}

// %.10g: enough digits to show why a value was refused, none of round-off's.
std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// What the record is, as read and as applied (docs/records.md, "What mdem run says it read").
std::string record_fact(const records::TimeSeries& read, const records::TimeSeries& applied, std::size_t npts,
                        const std::string& name) {
  auto peak = [](const records::TimeSeries& ts, double* when) {
    double p = 0.0;
    for (std::size_t k = 0; k < ts.values.size(); ++k)
      if (std::abs(ts.values[k]) > p) p = std::abs(ts.values[k]), *when = ts.t0 + ts.dt * double(k);
    return p;
  };
  double t_read = 0.0, t_applied = 0.0;
  const double pga_read = peak(read, &t_read), pga_applied = peak(applied, &t_applied);
  char line[400];
  std::snprintf(line, sizeof line,
                "record %s as read: NPTS %zu, DT %.6g s, duration %.6g s from t = %.6g s, PGA %.5g g (%.5g m/s2) at %.6g s; "
                "as applied: PGA %.5g g (%.5g m/s2)",
                name.c_str(), npts, read.dt, read.end_time() - read.t0, read.t0, pga_read / standard_gravity,
                pga_read, t_read, pga_applied / standard_gravity, pga_applied);
  return line;
}

// fact: for a record, what was read and applied (record_fact), else left empty.
// shortest_load: the shortest time the motion holds and the key that sets it (Scenario::shortest_load).
records::TimeSeries read_ground_motion(const Node& g, std::string* description, std::string* direction,
                                       std::string* fact, LoadTime* shortest_load) {
  const auto located = [](const Node& n) { return input_location(n.file(), n.line(), n.column(), n.path()); };
  g.allow_only({"apply", "kind", "direction", "amplitude", "period", "cycles", "duration", "ramp_cycles", "shape",
                "start", "file", "format", "unit", "dt", "column", "resample", "scale", "scale_to_pga", "baseline"});
  const std::string kind = g["kind"].choice({"sine", "impulse", "record"});
  *direction = g.has("direction") ? g["direction"].choice({"x", "z"}) : "x";
  records::TimeSeries ts, read;
  std::size_t npts = 0;
  std::string record_name;
  std::ostringstream what;
  if (kind == "sine") {
    records::SineSpec spec;
    spec.amplitude = g["amplitude"].quantity(D::acceleration, ranges::acceleration);
    // The sine is sampled 400 times a period: more than 5·10^7 samples is a slip of an exponent,
    // refused before the count is cast (ranges::cycles is the same bound); a period the run's Δt
    // cannot resolve is refused once Δt is known (Scenario::shortest_load, mdem run).
    spec.period = g["period"].quantity(D::time, ranges::sine_period);
    constexpr double kMaxSamples = 5e7;  // as records/support_motion.cpp
    if (auto v = g.optional("cycles")) {
      spec.cycles = v->number(ranges::cycles);
    } else if (auto v2 = g.optional("duration")) {
      spec.duration = v2->quantity(D::time, ranges::run_duration);
      if (spec.duration / spec.period * 400.0 > kMaxSamples)
        v2->fail(fmt::format("expected at most {:g} periods ({:g} s), got {}", kMaxSamples / 400.0,
                             kMaxSamples / 400.0 * spec.period, v2->text()));
    } else {
      g.fail("missing required key `cycles` (or `duration`)");
    }
    if (auto v = g.optional("ramp_cycles")) spec.ramp_cycles = v->number(ranges::ramp_cycles);
    spec.dt = spec.period / 400.0;
    *shortest_load = {spec.period, "the sine's period", located(g["period"])};
    ts = records::make_sine(spec);
    what << "sine " << g["amplitude"].text() << ", period " << g["period"].text();
  } else if (kind == "impulse") {
    records::ImpulseSpec spec;
    spec.amplitude = g["amplitude"].quantity(D::acceleration, ranges::acceleration);
    spec.duration = g["duration"].quantity(D::time, ranges::load_duration);
    if (auto v = g.optional("start")) spec.start = v->quantity(D::time, ranges::load_time);
    if (auto v = g.optional("shape")) {
      const std::string s = v->choice({"rectangular", "half_sine", "triangular"});
      spec.shape = s == "rectangular" ? records::ImpulseShape::rectangular
                   : s == "half_sine" ? records::ImpulseShape::half_sine : records::ImpulseShape::triangular;
    }
    *shortest_load = {spec.duration, "the impulse's duration", located(g["duration"])};
    ts = records::make_impulse(spec);
    what << "impulse " << g["amplitude"].text() << " for " << g["duration"].text();
  } else {
    const Node f = g["file"];
    const std::string path = f.resolve_path(f.text());
    std::string format = g.has("format") ? g["format"].choice({"at2", "csv", "single"}) : "";
    if (format.empty()) {
      const std::string ext = std::filesystem::path(path).extension().string();
      format = (ext == ".AT2" || ext == ".at2") ? "at2" : "csv";
    }
    records::Record rec;
    auto unit = [&] {
      if (!g.has("unit")) g.fail("missing required key `unit` (g, gal, m/s2) for a " + format + " record");
      try {
        return records::acceleration_unit(g["unit"].text());
      } catch (const std::exception& e) {
        g["unit"].fail(e.what());
      }
    };
    const std::string name = std::filesystem::path(path).filename().string();
    if (format != "csv")
      for (const char* key : {"column", "resample"})
        if (g.has(key))
          g[key].fail("expected only for a csv record (time and acceleration columns), got a" +
                      std::string(format == "at2" ? "n AT2 record, evenly sampled with one component" : " single-column record"));
    if (format == "at2") {
      rec = records::read_peer_at2(path);
      // An AT2 file states its unit and step; a key that says otherwise is a mistake, not an override.
      if (g.has("unit") && std::abs(unit() - rec.unit_to_si) > 1e-12 * rec.unit_to_si)
        g["unit"].fail("expected the unit the AT2 header states (" + rec.unit + ", " + name +
                       " line 3), got \"" + g["unit"].text() + "\"; leave `unit` out for an AT2 file");
      if (auto d = g.optional("dt"); d && std::abs(d->quantity(D::time, ranges::time_step) - rec.dt) > 1e-9 * rec.dt)
        d->fail("expected the DT the AT2 header states (" + shortest(rec.dt) + " s, " + name +
                " line 4), got \"" + d->text() + "\"; leave `dt` out for an AT2 file");
    } else if (format == "csv") {
      records::TextRecordOptions o;
      if (auto c = g.optional("column")) {
        const std::string text = c->text();
        if (!text.empty() && std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
          const int64_t k = c->integer(2, 1000);  // column 1 is time
          o.column.number = static_cast<int>(k);
        } else {
          o.column.name = c->text();
        }
      }
      if (auto v = g.optional("resample")) o.resample_dt = v->quantity(D::time, ranges::time_step);
      try {
        rec = records::read_time_columns(path, unit(), o);
      } catch (const InputError& e) {
        // A header name not in the file is the YAML's `column:` key that is wrong: located there,
        // naming the file's line (records/ knows only the record file).
        const std::string msg = e.what();
        const std::size_t key = msg.find(": column");
        const std::size_t expected = msg.find(": expected", key == std::string::npos ? 0 : key);
        if (o.column.name.empty() || key == std::string::npos || expected == std::string::npos ||
            msg.rfind(path + ":", 0) != 0)
          throw;
        const std::string line = msg.substr(path.size() + 1, msg.find(':', path.size() + 1) - path.size() - 1);
        g["column"].fail(msg.substr(expected + 2) + " (" + name + " line " + line + ")");
      }
      if (auto d = g.optional("dt"); d && std::abs(d->quantity(D::time, ranges::time_step) - rec.dt) > 1e-6 * rec.dt)
        d->fail("expected the step of the file's time column (" + shortest(rec.dt) + " s" +
                (o.resample_dt > 0 ? ", after `resample`" : "") + "), got \"" + d->text() +
                "\"; leave `dt` out for a csv record, or use `resample` to change the step");
    } else {
      rec = records::read_single_column(path, g["dt"].quantity(D::time, ranges::time_step), unit());
    }
    // The solver's clock starts at t = 0; a record that starts before it would lose its head.
    if (rec.acceleration.t0 < 0)
      f.fail("expected a record starting at t >= 0, got a first time of " + shortest(rec.acceleration.t0) +
             " s (" + name + " line " + std::to_string(rec.first_data_line) + "); shift its time column");
    ts = rec.acceleration;
    // Its step sets the shortest period it holds (Nyquist: two steps), after `resample`.
    *shortest_load = {2.0 * rec.acceleration.dt, "twice the record's step (" + shortest(rec.acceleration.dt) + " s" +
                                                (g.has("resample") ? " after `resample`" : "") + ", its shortest period)",
                 located(g.has("resample") ? g["resample"] : g.has("dt") ? g["dt"] : f)};
    what << name;
    if (!rec.description.empty()) what << " (" << rec.description << ")";
    read = rec.acceleration;
    npts = rec.npts;
    record_name = name;
  }
  if (auto v = g.optional("scale")) {
    ts = records::scaled(ts, v->number(ranges::scale_factor));
    if (!std::isfinite(records::peak_abs(ts)))
      v->fail("expected a factor that keeps the motion finite, got " + v->text());
  }
  if (auto v = g.optional("scale_to_pga")) {
    ts = records::scaled_to_pga(ts, v->quantity(D::acceleration, ranges::pga));
    what << ", scaled to PGA " << v->text();
  }
  *description = what.str();
  if (kind == "record") *fact = record_fact(read, ts, npts, record_name);
  return ts;
}

// load.pushover (docs/method.md, "Loads"): the deck's cap driven sideways along a monotonic
// ramp or a cyclic drift history (FEMA 461's protocol shape: each amplitude `repeat` times,
// triangular at constant speed), under a constant axial load; drift = the cap's displacement over
// the height of its centre of mass above the base (z = 0).
void read_pushover(const Node& po, const Node& load, Scenario& sc) {
  solver::Model& model = sc.model;
  if (load.has("ground_motion")) po.fail("expected either ground_motion or pushover, not both");
  if (load.has("platen")) po.fail("expected either platen or pushover, not both");
  po.allow_only({"axial_load", "start", "speed", "drift", "cycles", "repeat", "actuator_frequency"});
  const auto& names = model.assembly.division_names;
  const auto cap = std::find(names.begin(), names.end(), "cap");
  if (cap == names.end()) po.fail("expected load.top_mass beside it: the pushover drives the deck's cap");
  const auto division = static_cast<int32_t>(cap - names.begin());
  const solver::Assembly& a = model.assembly;
  double m = 0.0, mz = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.division[k] == division) {
      const solver::Material& mat = model.materials[static_cast<std::size_t>(division)];
      const double mk = solver::disc_mass(mat, a.radius[k], a.thickness) + (k < model.added_mass.size() ? model.added_mass[k] : 0.0);
      m += mk;
      mz += mk * a.z[k];
    }
  const double height = mz / m;
  solver::Actuator& act = model.loads.actuator;
  act.division = division;
  if (auto v = po.optional("axial_load")) act.axial_force = v->quantity(D::force, ranges::axial_force);
  if (auto v = po.optional("actuator_frequency")) act.frequency = v->quantity(D::frequency, ranges::frequency);
  const double start = po.has("start") ? po["start"].quantity(D::time, ranges::load_time)
                                       : std::max(0.1, 3.0 * model.loads.gravity_ramp);
  const double speed = po["speed"].quantity(D::velocity, ranges::load_velocity);
  act.time = {0.0, start};
  act.target = {0.0, 0.0};
  auto go_to = [&](double u) {
    act.time.push_back(act.time.back() + std::abs(u - act.target.back()) / speed);
    act.target.push_back(u);
  };
  std::ostringstream what;
  if (po.has("drift") == po.has("cycles")) po.fail("expected `drift` (monotonic) or `cycles` (a list of drift amplitudes)");
  if (auto v = po.optional("drift")) {
    const double drift = v->quantity(D::dimensionless, ranges::pushover_drift);
    go_to(drift * height);
    what << "pushover to " << v->text() << " drift";
  } else {
    int repeat = 2;
    if (auto r = po.optional("repeat")) {
      const int64_t n = r->integer(1, 10);
      repeat = static_cast<int>(n);
    }
    const auto items = po["cycles"].items();
    if (items.empty() || items.size() > 50) po["cycles"].fail("expected a list of 1 to 50 drift amplitudes");
    for (const Node& c : items) {
      const double drift = c.quantity(D::dimensionless, ranges::pushover_drift);
      for (int k = 0; k < repeat; ++k) {
        go_to(drift * height);
        go_to(-drift * height);
      }
    }
    go_to(0.0);
    what << "cyclic pushover, " << items.size() << " drift amplitudes × " << repeat;
  }
  what << " at " << po["speed"].text() << " (cap at " << height << " m, from t = " << start << " s to "
       << act.time.back() << " s)";
  if (act.axial_force > 0.0) what << ", axial load " << po["axial_load"].text();
  sc.record = what.str();
  if (model.settings.duration < act.time.back())
    sc.warnings.push_back(po.path() + ": the history ends at " + std::to_string(act.time.back()) +
                          " s, after the run's duration (" + std::to_string(model.settings.duration) + " s)");
  char line[160];
  std::snprintf(line, sizeof line, "pushover: drift is the cap's displacement over %.4g m, the height of its centre of mass", height);
  sc.facts.push_back(line);
}

Scenario read(const Node& root, const std::string& text, const ScenarioOptions& options) {
  root.allow_only({"name", "seed", "structure", "materials", "load", "duration", "time_step", "damping", "output",
                   "threads"});
  Scenario sc;
  solver::Model& model = sc.model;
  model.scenario_text = text;
  model.name = root.has("name") ? root["name"].text() : "unnamed scenario";
  if (auto v = root.optional("seed")) {
    const int64_t seed = v->integer(0, ranges::kMaxSeed);
    model.settings.seed = static_cast<uint64_t>(seed);
  }
  // The materials first: a packing without `kind` is the one they were calibrated on.
  const Node mats = root["materials"];
  if (!mats.is_map()) mats.fail("expected a map of division name → material");
  std::vector<MaterialSource> sources;
  for (const auto& [key, node] : mats.entries()) sources.emplace_back(node);

  double mean_diameter = 0.0;
  Reinforcement bars;
  structures::PackingSpec packing;  // the materials are checked against it (and adapted, if allowed)
  try {
    model.assembly = read_structure(root["structure"], model.settings.seed, sources, &mean_diameter, &packing, &bars);
  } catch (const InputError& e) {
    rethrow_located(root, e, {{"packing", "structure.packing"}, {"region", "structure"}, {"block", "structure"}});
  }
  const double t = model.assembly.thickness;

  // Materials per division: its own name, else `rebar`→`steel`, else `concrete`/`default`.
  std::vector<std::pair<std::string, solver::Material>> cache;
  std::vector<std::string> described;  // beside cache
  auto material_named = [&](const std::string& key) -> const solver::Material& {
    for (std::size_t c = 0; c < cache.size(); ++c)
      if (cache[c].first == key) {
        sc.material_properties.push_back(described[c]);
        return cache[c].second;
      }
    const auto entries = mats.entries();
    std::size_t at = 0;
    while (entries[at].first != key) ++at;
    std::string d;
    cache.emplace_back(key, read_material(sources[at], t, mean_diameter, packing, options, &sc.warnings, &d));
    described.push_back(d);
    sc.material_properties.push_back(d);
    return cache.back().second;
  };
  if (bars.built)
    for (const char* k : {"rebar", "steel", "stirrup"})
      if (mats.has(k))
        mats[k].fail("expected no material for the bars: a rebar disc is the concrete around the bar, and the steel is "
                     "structure.rebars (bar_diameter, bars_per_layer or spacing, steel: B500B | B500C | {E, f_y, f_u, eps_u})");
  for (const auto& division : model.assembly.division_names) {
    std::string key;
    for (const char* candidate : {division.c_str(), division == "rebar" ? "steel" : "", "concrete", "default"})
      if (*candidate && mats.has(candidate)) {
        key = candidate;
        break;
      }
    if (division == "ground" || division == "platen") {
      // Supports move as prescribed; their material only sets the springs that hold the structure.
      if (key.empty() && !cache.empty()) key = cache.front().first;
      if (key.empty()) key = mats.entries().empty() ? "" : mats.entries().front().first;
    }
    if (key.empty())
      mats.fail("no material for division `" + division + "`; give `materials." + division + "` or `materials.concrete`");
    model.materials.push_back(material_named(key));
    sc.material_names.push_back(key);
    // The concrete with a bar in it (solver/laws/steel_bar.hpp): the steel area of one bar line in
    // the slice, the grade's law, and the steel's extra mass over the concrete it displaces,
    // (ρ_s − ρ_c)·A_s per metre of bar, spread over the rebar disc (bulk density: × φ).
    const auto put_bars = [&](solver::Material& m, double count, double diameter, const SteelGrade& g) {
      m.bar_area = count * 0.25 * 3.141592653589793 * diameter * diameter;
      m.bar_inertia = count * 3.141592653589793 * std::pow(diameter, 4) / 64.0;
      m.bar_modulus = g.modulus;
      m.bar_yield = g.yield;
      m.bar_rupture_strain = g.rupture_strain;
      m.bar_hardening = (g.ultimate - g.yield) / (g.rupture_strain - g.yield / g.modulus);
      const double r = 0.5 * bars.link;
      m.density += m.packing_fraction * (steel_density - m.density) * m.bar_area * bars.link / (3.141592653589793 * r * r * t);
    };
    if (bars.built && division == "stirrup") {
      put_bars(model.materials.back(), bars.stirrups_per_line(), bars.stirrup_diameter, bars.stirrup_steel);
      sc.material_names.back() += " with stirrups";
      sc.facts.push_back(fmt::format("stirrups: {:g} legs of Ø{:g} mm {} every {:g} mm (transverse ratio {:.3f} % of {:g} m × "
                                     "the spacing), built as a line of rebar discs every {:g} mm with {:.0f} mm² of steel",
                                     bars.stirrup_legs, bars.stirrup_diameter * 1e3, bars.stirrup_steel.name,
                                     bars.stirrup_spacing * 1e3, 100.0 * bars.stirrup_ratio(), bars.thickness,
                                     bars.stirrup_lines * 1e3, model.materials.back().bar_area * 1e6));
    }
    if (bars.built && division == "rebar") {
      solver::Material& m = model.materials.back();
      const SteelGrade& g = bars.steel;
      put_bars(m, bars.bars_in_slice(), bars.bar_diameter, g);
      sc.material_names.back() += " with bars";
      char line[320];
      std::snprintf(line, sizeof line,
                    "reinforcement: %d layers of %.3g Ø%.0f mm %s bars per %.3g m slice (%.0f mm² per layer), "
                    "longitudinal ratio %.3f %% of %.3g × %.3g m",
                    bars.layers, bars.bars_in_slice(), bars.bar_diameter * 1e3, g.name.c_str(), t,
                    m.bar_area * 1e6, 100.0 * bars.ratio(), bars.width, bars.thickness);
      sc.facts.push_back(line);
    }
  }
  for (const auto& [key, node] : mats.entries()) {
    bool used = false;
    for (const auto& m : sc.material_names) used = used || m == key;
    if (!used && key != "default") {
      std::string names;
      for (const auto& d : model.assembly.division_names) names += (names.empty() ? "" : ", ") + d;
      node.fail("no division is called `" + key + "` in this structure (divisions: " + names + ")");
    }
  }

  const Node dur = root["duration"];
  model.settings.duration = dur.quantity(D::time, ranges::run_duration);
  sc.duration_at = input_location(dur.file(), dur.line(), dur.column(), dur.path());

  // Loads.
  solver::Loads& loads = model.loads;
  const Node load = root["load"];
  load.allow_only({"gravity", "gravity_ramp", "platen", "ground_motion", "top_mass", "cap_depth", "pushover"});
  if (load.has("cap_depth") && !load.has("top_mass")) load["cap_depth"].fail("expected top_mass beside it (the deck's mass)");
  if (auto v = load.optional("top_mass")) {
    // The deck (slab, bridge superstructure) is a rigid cap (docs/method.md, "The deck"): the
    // free discs whose centres lie within cap_depth of the structure's top become the division
    // "cap", unbreakable and stiffened with the deck's mass so that they move as one body, tied to
    // the members below by those members' own pore-springs (Material::cap). The deck's mass is
    // spread over the cap's discs in proportion to their own, so the cap is uniform and no disc
    // of the structure below is heavier than its material makes it.
    const double mass = v->quantity(D::mass, ranges::deck_mass);
    solver::Assembly& a = model.assembly;
    double ztop = -1e300, dmax = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a.support[k] == 0) {
        ztop = std::max(ztop, a.z[k] + a.radius[k]);
        dmax = std::max(dmax, 2.0 * a.radius[k]);
      }
    const double depth = load.has("cap_depth") ? load["cap_depth"].quantity(D::length, ranges::member_length) : 2.0 * dmax;
    std::vector<std::size_t> top;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a.support[k] == 0 && a.z[k] > ztop - depth) top.push_back(k);
    // Only discs held by at least two pore-springs (eq. 3's range) to others of the cap: a random
    // packing leaves a disc at a corner with a single bond, and a cap disc carries 50–300× its
    // own mass of deck, a pendulum that never settles. Dropped discs stay in their member.
    for (bool dropped = true; dropped;) {
      dropped = false;
      for (std::size_t u = 0; u < top.size(); ++u) {
        const std::size_t i = top[u];
        const double alpha = model.materials[static_cast<std::size_t>(a.division[i])].alpha;
        int held = 0;
        for (std::size_t j : top)
          if (j != i && std::hypot(a.x[j] - a.x[i], a.z[j] - a.z[i]) < alpha * (a.radius[i] + a.radius[j])) ++held;
        if (held < 2) {
          top.erase(top.begin() + static_cast<std::ptrdiff_t>(u));
          dropped = true;
          break;
        }
      }
    }
    std::vector<int64_t> from(model.materials.size(), 0);
    for (std::size_t k : top) ++from[static_cast<std::size_t>(a.division[k])];
    if (top.size() < 2) v->fail("the structure has fewer than two free discs within cap_depth of its top to carry it");
    if (top.size() * 2 > a.size()) (load.has("cap_depth") ? load["cap_depth"] : *v).fail("expected a cap of less than half the structure's discs (a smaller cap_depth)");
    const auto host = static_cast<std::size_t>(std::max_element(from.begin(), from.end()) - from.begin());
    const int32_t cap = a.division_index("cap");
    for (std::size_t dv = 0; dv < model.materials.size(); ++dv)
      if (a.division_names[dv] != "ground" && a.division_names[dv] != "platen")
        a.joints.push_back({cap, static_cast<int32_t>(dv), solver::JointKind::bonded});
    double own = 0.0;
    for (std::size_t k : top) {
      const solver::Material& m = model.materials[static_cast<std::size_t>(a.division[k])];
      own += solver::disc_mass(m, a.radius[k], a.thickness);
    }
    solver::Material capm = model.materials[host];
    capm.cap = true;
    capm.bar_area = 0.0;
    capm.beta = 1e9;        // never breaks by tension
    capm.cohesion = 1e30;   // nor by shear
    capm.softening_opening = 0.0;
    capm.compression_peak_strain = 0.0;  // nor crushes

    const double heavier = (own + mass) / own;  // its springs stiffen with its mass: its own vibrations as fast as the concrete's
    capm.kn_pore *= heavier; capm.ks_pore *= heavier; capm.kn_contact *= heavier; capm.ks_contact *= heavier;
    model.materials.push_back(capm);
    sc.material_names.push_back("cap (" + sc.material_names[host] + ", rigid)");
    sc.material_properties.push_back("the deck: " + sc.material_properties[host] +
                                     "; its springs never break and are stiffened with the deck's mass");
    model.added_mass.assign(a.size(), 0.0);
    double zmin = 1e300;
    for (std::size_t k : top) {
      const solver::Material& m = model.materials[static_cast<std::size_t>(a.division[k])];
      model.added_mass[k] = mass * solver::disc_mass(m, a.radius[k], a.thickness) / own;
      a.division[k] = cap;
      zmin = std::min(zmin, a.z[k]);
    }
    char line[240];
    std::snprintf(line, sizeof line, "deck: a rigid cap of %zu discs from z = %.3g m to the top (%.3g m), %.4g kg of deck on %.4g kg of its own",
                  top.size(), zmin, ztop, mass, own);
    sc.facts.push_back(line);
  }
  if (auto g = load.optional("gravity")) {
    const std::string w = g->text();
    if (w == "on" || w == "off" || w == "yes" || w == "no" || w == "true" || w == "false")
      loads.gravity = g->boolean() ? standard_gravity : 0.0;
    else
      loads.gravity = g->quantity(D::acceleration, ranges::gravity);
  }
  if (auto v = load.optional("gravity_ramp")) loads.gravity_ramp = v->quantity(D::time, ranges::load_time);
  loads.supports.assign(model.assembly.support_names.size(), {});
  for (std::size_t k = 0; k < model.assembly.support_names.size(); ++k)
    if (model.assembly.support_names[k] == "ground") loads.supports[k].kind = solver::SupportMotion::Kind::ground;
  if (auto p = load.optional("platen")) {
    p->allow_only({"velocity"});
    const double v = (*p)["velocity"].quantity(D::velocity, ranges::load_velocity);
    bool found = false;
    for (std::size_t k = 0; k < model.assembly.support_names.size(); ++k)
      if (model.assembly.support_names[k] == "platen_top") {
        loads.supports[k] = {solver::SupportMotion::Kind::constant_velocity, 0.0, -v};
        found = true;
      }
    if (!found) p->fail("this structure has no platens (use template: specimen or block with support: platens)");
    sc.record = "platen at " + (*p)["velocity"].text() + " (constant-rate deformation)";
  }
  std::string record_fact;  // what the record is, as read and as applied (read_ground_motion)
  if (auto g = load.optional("ground_motion")) {
    const std::string apply = (*g)["apply"].choice({"support", "body"});
    std::string direction;
    std::string fact;
    const records::TimeSeries ts = read_ground_motion(*g, &sc.record, &direction, &fact, &sc.shortest_load);
    if (!fact.empty()) sc.facts.push_back(fact);  // printed by mdem run, kept in /meta/facts and in the report's notes
    record_fact = fact;
    // Sampled finely enough for linear interpolation at the solver's Δt; baseline-corrected
    // for support motion so the ground does not drift away.
    const double sample_dt = std::min(ts.dt, 1e-3);
    const bool baseline = g->has("baseline") ? (*g)["baseline"].boolean() : (*g)["kind"].text() == "record";
    SampledMotion motion;
    try {
      motion = records::prepare_support_motion(ts, sample_dt, baseline);
    } catch (const InputError& e) {  // too few samples to correct, too many to hold: at the record's key
      const std::string why = e.what();
      (g->has("file") ? (*g)["file"] : *g)
          .fail(why + (why.starts_with("baseline:") ? "; or leave the motion uncorrected with `baseline: no`" : ""));
    }
    loads.ground.apply = apply == "support" ? solver::MotionApply::support : solver::MotionApply::body;
    (direction == "x" ? loads.ground.x : loads.ground.z) = std::move(motion);
    if (apply == "support" && std::find(model.assembly.support_names.begin(), model.assembly.support_names.end(),
                                        "ground") == model.assembly.support_names.end())
      (*g)["apply"].fail("this structure has no ground supports; use apply: body");
    sc.record = (apply == "support" ? "support motion: " : "body acceleration: ") + sc.record;
  }
  if (auto po = load.optional("pushover")) read_pushover(*po, load, sc);

  if (auto ts = root.optional("time_step")) {
    ts->allow_only({"safety", "factor", "dt"});
    if (auto v = ts->optional("safety")) model.settings.dt_safety = v->number(ranges::dt_safety);
    if (auto v = ts->optional("factor")) model.settings.dt_factor = v->number(ranges::dt_factor);
    if (auto v = ts->optional("dt")) {
      model.settings.dt = v->quantity(D::time, ranges::time_step);
      sc.dt_at = input_location(v->file(), v->line(), v->column(), v->path());
    }
  }
  if (auto dm = root.optional("damping")) {
    dm->allow_only({"ratio", "frequency"});
    if (auto v = dm->optional("ratio")) model.settings.damping_ratio = v->number(ranges::damping_ratio);
    if (auto v = dm->optional("frequency")) model.settings.damping_frequency = v->quantity(D::frequency, ranges::frequency);
  }
  if (auto out = root.optional("output")) {
    out->allow_only({"frames_every", "series_every"});
    if (auto v = out->optional("frames_every")) {
      sc.frames_every = v->quantity(D::time, ranges::output_every);
      sc.frames_every_at = input_location(v->file(), v->line(), v->column(), v->path());
    }
    if (auto v = out->optional("series_every")) {
      sc.series_every = v->quantity(D::time, ranges::output_every);
      sc.series_every_at = input_location(v->file(), v->line(), v->column(), v->path());
    }
  }
  // Absent or `auto`: 0, which mdem run resolves to the usable cores, adapted while running
  // (solver/threads.hpp); a Simulation built from it directly runs on 1 thread.
  model.settings.threads = 0;
  if (auto v = root.optional("threads"); v && v->text() != "auto") {
    const int64_t th = v->integer(1, 1024);  // or auto
    model.settings.threads = static_cast<int>(th);
  }
  // Said once the whole file is read: bad input further down stays a single line.
  if (!record_fact.empty() && options.note) options.note(record_fact);
  return sc;
}

}  // namespace

records::TimeSeries read_ground_motion(const Node& ground_motion) {
  std::string description, direction, fact;
  LoadTime shortest;
  return read_ground_motion(ground_motion, &description, &direction, &fact, &shortest);
}

Scenario load_scenario(const std::string& path, const ScenarioOptions& options) {
  const Node root = Node::load_file(path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return read(root, text.str(), options);
}

Scenario load_scenario_text(const std::string& text, const std::string& name, const ScenarioOptions& options) {
  return read(Node::load_string(text, name), text, options);
}

}  // namespace mdem::app
