// scenario.yaml reader (see scenario.hpp and docs/input-format.md).
#include "app/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/material_file.hpp"
#include "app/yaml_reader.hpp"
#include "mdem/constants.hpp"
#include "records/records.hpp"
#include "structures/templates.hpp"

namespace mdem::app {
namespace {

using D = Dimension;

structures::PackingSpec read_packing(const Node& n) {
  n.allow_only({"kind", "diameter", "min_diameter", "max_diameter"});
  structures::PackingSpec p;
  const std::string kind = n["kind"].choice({"triangular", "random"});
  if (kind == "triangular") {
    p = structures::PackingSpec::triangular_lattice(n["diameter"].quantity_positive(D::length));
  } else {
    const double dmin = n["min_diameter"].quantity_positive(D::length);
    const double dmax = n["max_diameter"].quantity_positive(D::length);
    if (dmax < dmin) n["max_diameter"].fail("expected max_diameter ≥ min_diameter");
    p = structures::PackingSpec::random_sizes(dmin, dmax);
  }
  return p;
}

structures::GroundSpec read_ground(const std::optional<Node>& n) {
  structures::GroundSpec g;
  if (!n) return g;
  n->allow_only({"rows", "margin", "diameter"});
  if (auto v = n->optional("rows")) {
    const int64_t rows = v->integer();
    if (rows < 1 || rows > 10) v->fail("expected a whole number of rows from 1 to 10");
    g.rows = static_cast<int>(rows);
  }
  if (auto v = n->optional("margin")) g.margin = v->quantity_non_negative(D::length);
  if (auto v = n->optional("diameter")) g.diameter = v->quantity_positive(D::length);
  return g;
}

template <typename T>
void set_length(const Node& s, const char* key, T& field) {
  if (auto v = s.optional(key)) field = v->quantity_positive(D::length);
}

solver::Assembly read_structure(const Node& s, uint64_t seed, double* mean_diameter, std::string* packing_kind) {
  const std::string kind = s["template"].choice({"specimen", "frame", "wall", "framed_wall", "rc_pier", "block"});
  const auto packing = [&] {
    structures::PackingSpec p = read_packing(s["packing"]);
    *packing_kind = p.kind == structures::PackingKind::triangular ? "triangular" : "random";
    return p;
  };
  if (kind == "specimen") {
    s.allow_only({"template", "width", "height", "thickness", "packing", "platen_rows"});
    structures::SpecimenSpec spec;
    set_length(s, "width", spec.width);
    set_length(s, "height", spec.height);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    if (auto v = s.optional("platen_rows")) {
      const int64_t rows = v->integer();
      if (rows < 1 || rows > 10) v->fail("expected a whole number of rows from 1 to 10");
      spec.platen_rows = static_cast<int>(rows);
    }
    *mean_diameter = spec.packing.typical();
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
    if (auto v = s.optional("footing_height")) spec.footing_height = v->quantity_non_negative(D::length);
    if (auto v = s.optional("footing_overhang")) spec.footing_overhang = v->quantity_non_negative(D::length);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    spec.ground = read_ground(s.optional("ground"));
    *mean_diameter = spec.packing.typical();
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
    *mean_diameter = spec.packing.typical();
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
    *mean_diameter = spec.packing.typical();
    return structures::make_framed_wall(spec, seed);
  }
  if (kind == "rc_pier") {
    s.allow_only({"template", "width", "height", "thickness", "packing", "rebars", "ground"});
    structures::RcPierSpec spec;
    set_length(s, "width", spec.width);
    set_length(s, "height", spec.height);
    set_length(s, "thickness", spec.thickness);
    spec.packing = packing();
    if (auto r = s.optional("rebars")) {
      r->allow_only({"length", "count", "cover", "diameter", "anchored"});
      if (auto v = r->optional("length")) spec.rebars.length = structures::rebar_length_from(v->choice({"long", "short"}), v->path());
      if (auto v = r->optional("count")) {
        const int64_t c = v->integer();
        if (c < 1 || c > 50) v->fail("expected a whole number of bars from 1 to 50");
        spec.rebars.count = static_cast<int>(c);
      }
      if (auto v = r->optional("cover")) spec.rebars.cover = v->quantity_positive(D::length);
      if (auto v = r->optional("diameter")) spec.rebars.diameter = v->quantity_positive(D::length);
      if (auto v = r->optional("anchored")) spec.rebars.anchored = v->boolean();
    }
    spec.ground = read_ground(s.optional("ground"));
    *mean_diameter = spec.packing.typical();
    return structures::make_rc_pier(spec, seed);
  }
  // block: the benchmark lattice (nx × nz equal discs) on ground rows or between platens.
  s.allow_only({"template", "nx", "nz", "diameter", "thickness", "support"});
  const int64_t nx = s["nx"].integer(), nz = s["nz"].integer();
  if (nx < 1) s["nx"].fail("expected a positive whole number");
  if (nz < 1) s["nz"].fail("expected a positive whole number");
  const double d = s["diameter"].quantity_positive(D::length);
  structures::BlockSupport support = structures::BlockSupport::ground;
  if (auto v = s.optional("support")) {
    const std::string w = v->choice({"none", "ground", "platens"});
    support = w == "none" ? structures::BlockSupport::none
              : w == "ground" ? structures::BlockSupport::ground : structures::BlockSupport::platens;
  }
  solver::Assembly a = structures::triangular_block(nx, nz, d, support);
  if (auto v = s.optional("thickness")) a.thickness = v->quantity_positive(D::length);
  *mean_diameter = d;
  *packing_kind = "triangular";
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

// A material is a path to a material.yaml, or an inline map of micro-parameters; either may
// be a map {file: ..., stiffness_scale: k} to scale the springs (e.g. steel = 15 × concrete).
solver::Material read_material(const Node& n, double thickness, double mean_diameter, const std::string& packing,
                               std::string* name, std::vector<std::string>* warnings) {
  MaterialFile file;
  double scale = 1.0;
  if (n.is_scalar()) {
    file = load_material_file(n.resolve_path(n.text()));
    *name = file.name.empty() ? n.text() : file.name;
  } else if (n.has("file")) {
    n.allow_only({"file", "stiffness_scale"});
    file = load_material_file(n["file"].resolve_path(n["file"].text()));
    if (auto v = n.optional("stiffness_scale")) scale = v->positive();
    *name = file.name.empty() ? n["file"].text() : file.name;
  } else {
    file = read_inline_material(n, thickness);
    *name = n.path();
  }
  std::vector<std::string> w;
  solver::Material m = material_for(file, thickness, mean_diameter, packing, &w);
  for (auto& s : w) warnings->push_back(n.path() + ": " + s);
  m.kn_pore *= scale;
  m.ks_pore *= scale;
  m.kn_contact *= scale;
  m.ks_contact *= scale;
  return m;
}

records::TimeSeries read_ground_motion(const Node& g, std::string* description, std::string* direction) {
  g.allow_only({"apply", "kind", "direction", "amplitude", "period", "cycles", "duration", "ramp_cycles", "shape",
                "start", "file", "format", "unit", "dt", "scale", "scale_to_pga", "baseline"});
  const std::string kind = g["kind"].choice({"sine", "impulse", "record"});
  *direction = g.has("direction") ? g["direction"].choice({"x", "z"}) : "x";
  records::TimeSeries ts;
  std::ostringstream what;
  if (kind == "sine") {
    records::SineSpec spec;
    spec.amplitude = g["amplitude"].quantity(D::acceleration);
    spec.period = g["period"].quantity_positive(D::time);
    if (auto v = g.optional("cycles")) spec.cycles = v->positive();
    else if (auto v2 = g.optional("duration")) spec.duration = v2->quantity_positive(D::time);
    else g.fail("missing required key `cycles` (or `duration`)");
    if (auto v = g.optional("ramp_cycles")) spec.ramp_cycles = v->non_negative();
    spec.dt = spec.period / 400.0;
    ts = records::make_sine(spec);
    what << "sine " << g["amplitude"].text() << ", period " << g["period"].text();
  } else if (kind == "impulse") {
    records::ImpulseSpec spec;
    spec.amplitude = g["amplitude"].quantity(D::acceleration);
    spec.duration = g["duration"].quantity_positive(D::time);
    if (auto v = g.optional("start")) spec.start = v->quantity_non_negative(D::time);
    if (auto v = g.optional("shape")) {
      const std::string s = v->choice({"rectangular", "half_sine", "triangular"});
      spec.shape = s == "rectangular" ? records::ImpulseShape::rectangular
                   : s == "half_sine" ? records::ImpulseShape::half_sine : records::ImpulseShape::triangular;
    }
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
    if (format == "at2") rec = records::read_peer_at2(path);
    else if (format == "csv") rec = records::read_two_column(path, unit());
    else rec = records::read_single_column(path, g["dt"].quantity_positive(D::time), unit());
    ts = rec.acceleration;
    what << std::filesystem::path(path).filename().string();
    if (!rec.description.empty()) what << " (" << rec.description << ")";
  }
  if (auto v = g.optional("scale")) ts = records::scaled(ts, v->number());
  if (auto v = g.optional("scale_to_pga")) {
    ts = records::scaled_to_pga(ts, v->quantity_positive(D::acceleration));
    what << ", scaled to PGA " << v->text();
  }
  *description = what.str();
  return ts;
}

Scenario read(const Node& root, const std::string& text) {
  root.allow_only({"name", "seed", "structure", "materials", "load", "duration", "time_step", "damping", "output",
                   "threads"});
  Scenario sc;
  solver::Model& model = sc.model;
  model.scenario_text = text;
  model.name = root.has("name") ? root["name"].text() : "unnamed scenario";
  if (auto v = root.optional("seed")) {
    const int64_t seed = v->integer();
    if (seed < 0) v->fail("expected a non-negative whole number");
    model.settings.seed = static_cast<uint64_t>(seed);
  }
  double mean_diameter = 0.0;
  std::string packing;  // the materials are adapted to it (a lattice has its own spring relations)
  try {
    model.assembly = read_structure(root["structure"], model.settings.seed, &mean_diameter, &packing);
  } catch (const InputError& e) {
    rethrow_located(root, e, {{"packing", "structure.packing"}, {"region", "structure"}, {"block", "structure"}});
  }
  const double t = model.assembly.thickness;

  // Materials per division: its own name, else `rebar`→`steel`, else `concrete`/`default`.
  const Node mats = root["materials"];
  if (!mats.is_map()) mats.fail("expected a map of division name → material");
  std::vector<std::pair<std::string, solver::Material>> cache;
  auto material_named = [&](const std::string& key) -> const solver::Material& {
    for (auto& [k, m] : cache)
      if (k == key) return m;
    std::string name;
    cache.emplace_back(key, read_material(mats[key], t, mean_diameter, packing, &name, &sc.warnings));
    return cache.back().second;
  };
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
  model.settings.duration = dur.quantity_positive(D::time);

  // Loads.
  solver::Loads& loads = model.loads;
  const Node load = root["load"];
  load.allow_only({"gravity", "gravity_ramp", "platen", "ground_motion", "top_mass"});
  if (auto v = load.optional("top_mass")) {
    // Superimposed mass (slab, deck) shared equally by the free discs of the top three rows
    // (a cap, so no single row of bonds carries the whole inertia of the deck).
    const double mass = v->quantity_positive(D::mass);
    const solver::Assembly& a = model.assembly;
    double ztop = -1e300, rmax = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a.support[k] == 0) {
        ztop = std::max(ztop, a.z[k]);
        rmax = std::max(rmax, a.radius[k]);
      }
    std::vector<std::size_t> top;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a.support[k] == 0 && a.z[k] > ztop - 4.5 * rmax) top.push_back(k);
    if (top.empty()) v->fail("the structure has no free discs to carry it");
    model.added_mass.assign(a.size(), 0.0);
    for (std::size_t k : top) model.added_mass[k] = mass / static_cast<double>(top.size());
  }
  if (auto g = load.optional("gravity")) {
    const std::string w = g->text();
    if (w == "on" || w == "off" || w == "yes" || w == "no" || w == "true" || w == "false")
      loads.gravity = g->boolean() ? standard_gravity : 0.0;
    else
      loads.gravity = g->quantity_non_negative(D::acceleration);
  }
  if (auto v = load.optional("gravity_ramp")) loads.gravity_ramp = v->quantity_non_negative(D::time);
  loads.supports.assign(model.assembly.support_names.size(), {});
  for (std::size_t k = 0; k < model.assembly.support_names.size(); ++k)
    if (model.assembly.support_names[k] == "ground") loads.supports[k].kind = solver::SupportMotion::Kind::ground;
  if (auto p = load.optional("platen")) {
    p->allow_only({"velocity"});
    const double v = (*p)["velocity"].quantity_positive(D::velocity);
    bool found = false;
    for (std::size_t k = 0; k < model.assembly.support_names.size(); ++k)
      if (model.assembly.support_names[k] == "platen_top") {
        loads.supports[k] = {solver::SupportMotion::Kind::constant_velocity, 0.0, -v};
        found = true;
      }
    if (!found) p->fail("this structure has no platens (use template: specimen or block with support: platens)");
    sc.record = "platen at " + (*p)["velocity"].text() + " (constant-rate deformation)";
  }
  if (auto g = load.optional("ground_motion")) {
    const std::string apply = (*g)["apply"].choice({"support", "body"});
    std::string direction;
    const records::TimeSeries ts = read_ground_motion(*g, &sc.record, &direction);
    // Sampled finely enough for linear interpolation at the solver's Δt; baseline-corrected
    // for support motion so the ground does not drift away.
    const double sample_dt = std::min(ts.dt, 1e-3);
    const bool baseline = g->has("baseline") ? (*g)["baseline"].boolean() : (*g)["kind"].text() == "record";
    SampledMotion motion = records::prepare_support_motion(ts, sample_dt, baseline);
    loads.ground.apply = apply == "support" ? solver::MotionApply::support : solver::MotionApply::body;
    (direction == "x" ? loads.ground.x : loads.ground.z) = std::move(motion);
    if (apply == "support" && std::find(model.assembly.support_names.begin(), model.assembly.support_names.end(),
                                        "ground") == model.assembly.support_names.end())
      (*g)["apply"].fail("this structure has no ground supports; use apply: body");
    sc.record = (apply == "support" ? "support motion: " : "body acceleration: ") + sc.record;
  }

  if (auto ts = root.optional("time_step")) {
    ts->allow_only({"safety", "factor", "dt"});
    if (auto v = ts->optional("safety")) model.settings.dt_safety = v->range(0.0, 1.0, true, false);
    if (auto v = ts->optional("factor")) model.settings.dt_factor = v->positive();
    if (auto v = ts->optional("dt")) model.settings.dt = v->quantity_positive(D::time);
  }
  if (auto dm = root.optional("damping")) {
    dm->allow_only({"ratio", "frequency"});
    if (auto v = dm->optional("ratio")) model.settings.damping_ratio = v->range(0.0, 1.0, false, false);
    if (auto v = dm->optional("frequency")) model.settings.damping_frequency = v->quantity_positive(D::frequency);
  }
  if (auto out = root.optional("output")) {
    out->allow_only({"frames_every", "series_every"});
    if (auto v = out->optional("frames_every")) sc.frames_every = v->quantity_positive(D::time);
    if (auto v = out->optional("series_every")) sc.series_every = v->quantity_positive(D::time);
  }
  if (auto v = root.optional("threads")) {
    const int64_t th = v->integer();
    if (th < 1 || th > 1024) v->fail("expected a whole number of threads from 1 to 1024");
    model.settings.threads = static_cast<int>(th);
  }
  return sc;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const Node root = Node::load_file(path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return read(root, text.str());
}

Scenario load_scenario_text(const std::string& text, const std::string& name) {
  return read(Node::load_string(text, name), text);
}

}  // namespace mdem::app
