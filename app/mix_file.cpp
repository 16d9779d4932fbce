// mix.yaml reader (see mix_file.hpp and docs/input-format.md, "mix.yaml").
#include "app/mix_file.hpp"

#include <cmath>
#include <sstream>

#include "app/input_ranges.hpp"
#include "app/yaml_reader.hpp"

namespace mdem::app {
namespace {

using D = Dimension;

std::string mpa(double pa) {
  std::ostringstream o;
  o << pa / 1e6 << " MPa";
  return o.str();
}

void read_gravel(const Node& g, calibrate::SpecimenGeometry& s) {
  if (!g.is_map()) g.fail("expected a map, e.g. {min_diameter: 5 mm, max_diameter: 10 mm}");
  g.allow_only({"min_diameter", "max_diameter", "grading", "diameter", "packing"});
  const std::string packing = g.has("packing") ? g["packing"].choice({"random", "triangular"}) : "random";
  if (packing == "triangular") {
    if (g.has("min_diameter") || g.has("max_diameter") || g.has("grading"))
      g.fail("a triangular packing has one `diameter`, not sizes or a grading");
    s.triangular = true;
    s.diameter = g["diameter"].quantity(D::length, ranges::disc_diameter);
    s.sizes = structures::SizeDistribution::uniform(s.diameter, s.diameter);
    return;
  }
  if (g.has("diameter")) {
    const double d = g["diameter"].quantity(D::length, ranges::disc_diameter);
    if (g.has("min_diameter") || g.has("max_diameter") || g.has("grading"))
      g.fail("give either `diameter` or `min_diameter`/`max_diameter` or `grading`");
    s.sizes = structures::SizeDistribution::uniform(d, d);
    return;
  }
  if (auto gr = g.optional("grading")) {
    if (g.has("min_diameter") || g.has("max_diameter"))
      g.fail("give either `grading` or `min_diameter`/`max_diameter`, not both");
    if (!gr->is_sequence()) gr->fail("expected a list of {diameter: ..., passing: ...} points, finest first");
    const std::vector<Node> points = gr->items();
    if (points.size() < 2) gr->fail("expected at least two sieve points");
    structures::SizeDistribution d;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Node& p = points[k];
      if (!p.is_map()) p.fail("expected {diameter: ..., passing: ...}");
      p.allow_only({"diameter", "passing"});
      const double dia = p["diameter"].quantity(D::length, ranges::disc_diameter);
      const double pass = p["passing"].quantity(D::dimensionless, ranges::passing);  // a fraction, or 0% to 100%
      if (k > 0 && !(dia > d.grading_diameter.back())) p["diameter"].fail("expected diameters in increasing order");
      if (k > 0 && pass < d.grading_passing.back()) p["passing"].fail("expected a non-decreasing passing fraction");
      if (k == 0 && pass != 0.0) p["passing"].fail("the first (finest) point must pass 0");
      if (k + 1 == points.size() && pass != 1.0) p["passing"].fail("the last (coarsest) point must pass 100%");
      d.grading_diameter.push_back(dia);
      d.grading_passing.push_back(pass);
    }
    d.min_diameter = d.grading_diameter.front();
    d.max_diameter = d.grading_diameter.back();
    s.sizes = d;
    return;
  }
  const double dmin = g["min_diameter"].quantity(D::length, ranges::disc_diameter);
  const Node maxn = g["max_diameter"];
  const double dmax = maxn.quantity(D::length, ranges::disc_diameter);
  if (dmax < dmin) maxn.fail("expected at least min_diameter (" + std::to_string(dmin * 1e3) + " mm)");
  s.sizes = structures::SizeDistribution::uniform(dmin, dmax);
}

void read_model(const Node& m, calibrate::Mix& mix) {
  if (!m.is_map()) m.fail("expected a map of model choices");
  m.allow_only({"bonding_range", "pore_share", "pore_friction", "contact_friction", "dashpot_ratio", "shear_ratio"});
  if (auto v = m.optional("bonding_range")) mix.alpha = v->number(ranges::bonding_range);
  if (auto v = m.optional("pore_share")) mix.pore_share = v->number(ranges::pore_share);
  if (auto v = m.optional("pore_friction")) mix.pore_friction = v->number(ranges::friction);
  if (auto v = m.optional("contact_friction")) mix.contact_friction = v->number(ranges::friction);
  if (auto v = m.optional("dashpot_ratio")) mix.dashpot_ratio = v->number(ranges::mix_dashpot_ratio);
  if (auto v = m.optional("shear_ratio")) mix.shear_ratio = v->number(ranges::mix_shear_ratio);
}

calibrate::Mix read_mix(const Node& root) {
  if (!root.is_map()) root.fail("expected a map of mix properties (docs/input-format.md, \"mix.yaml\")");
  root.allow_only({"mix", "youngs_modulus", "poisson_ratio", "density", "compressive_strength", "tensile_strength",
                   "yield_strength", "strain_at_peak", "fracture_energy", "gravel", "specimen", "seeds", "plane", "model", "priority"});
  calibrate::Mix mix;
  mix.name = root.has("mix") ? root["mix"].text() : "";
  // Physical ranges (docs/input-format.md, "mix.yaml"): from soft mortars and masonry to steel,
  // with room on both sides; beyond them is a slip of a unit or an exponent.
  mix.youngs_modulus = root["youngs_modulus"].quantity(D::pressure, ranges::youngs_modulus);
  mix.density = root["density"].quantity(D::density, ranges::density);
  if (auto v = root.optional("plane"))
    mix.plane = v->choice({"plane_stress", "plane_strain"}) == "plane_strain" ? calibrate::PlaneMode::plane_strain
                                                                              : calibrate::PlaneMode::plane_stress;
  {
    const Node nu = root["poisson_ratio"];
    mix.poisson_ratio = nu.number(ranges::poisson_ratio);
    // A network of normal and shear springs has ν ≤ 1/3 as a sheet (ks ≥ 0); in plane strain
    // the sheet's ν is ν/(1 − ν), so ν ≤ 1/4.
    if (mix.plane == calibrate::PlaneMode::plane_stress && mix.poisson_ratio > 1.0 / 3.0 + 1e-12)
      nu.fail("expected at most 1/3, what a disc model reaches in plane stress (1/4 in plane strain), got \"" + nu.text() + "\"");
    if (mix.plane == calibrate::PlaneMode::plane_strain && mix.poisson_ratio > 0.25 + 1e-12)
      nu.fail("expected at most 1/4, what a disc model reaches in plane strain (1/3 in plane stress), got \"" + nu.text() + "\"");
  }
  if (auto y = root.optional("yield_strength")) {
    if (root.has("compressive_strength") || root.has("tensile_strength"))
      y->fail("give either `yield_strength` (steel: tension only) or the concrete strengths, not both");
    mix.tensile_strength = y->quantity(D::pressure, ranges::strength);
    mix.compressive_strength = 0.0;
  } else {
    const Node fc = root["compressive_strength"];
    mix.compressive_strength = fc.quantity(D::pressure, ranges::strength);
    if (auto ft = root.optional("tensile_strength")) {
      mix.tensile_strength = ft->quantity(D::pressure, ranges::strength);
      if (!(mix.tensile_strength < mix.compressive_strength))
        ft->fail("expected less than compressive_strength (" + mpa(mix.compressive_strength) + "), got \"" + ft->text() + "\"");
    } else {
      // Eurocode 2 table 3.1: f_ctm = 0.30·f_ck^(2/3), f_ck = f_cm − 8 MPa, classes up to C50/60.
      const double fck = mix.compressive_strength / 1e6 - 8.0;
      if (!(fck >= 12.0 && fck <= 50.0))
        root.fail("tensile_strength is missing and compressive_strength " + mpa(mix.compressive_strength) +
                  " is outside the Eurocode 2 classes C12 to C50/60 (f_cm 20 to 58 MPa) its default f_ctm needs; give tensile_strength");
      mix.tensile_strength = calibrate::eurocode_tensile_strength(mix.compressive_strength);
      mix.tensile_from_eurocode = true;
    }
  }
  // Softening pore-springs: the mix's G_f, else fib Model Code 2010 for concrete; steel (tension
  // only) and `fracture_energy: 0 J/m2` keep the paper's one-step break.
  if (auto v = root.optional("fracture_energy")) {
    mix.fracture_energy = v->quantity(D::energy_per_area, ranges::fracture_energy);
  } else if (mix.compressive_strength > 0.0) {
    mix.fracture_energy = calibrate::fib_fracture_energy(mix.compressive_strength);
    mix.fracture_energy_from_fib = true;
  }
  // ε_c1, fitted (docs/calibration.md, "Strain at peak"); EC2's when absent; `none`: not fitted.
  if (auto v = root.optional("strain_at_peak")) {
    if (v->is_scalar() && v->text() == "none") {
      mix.strain_at_peak = 0.0;
    } else {
      mix.strain_at_peak = v->quantity(D::dimensionless, ranges::strain_at_peak);  // e.g. `2.2 ‰`, or none
    }
  } else if (mix.compressive_strength > 0.0) {
    mix.strain_at_peak = calibrate::eurocode_strain_at_peak(mix.compressive_strength);
    mix.strain_at_peak_from_eurocode = true;
  }
  if (auto g = root.optional("gravel")) read_gravel(*g, mix.specimen);
  if (auto s = root.optional("specimen")) {
    if (!s->is_map()) s->fail("expected a map, e.g. {width: 100 mm, height: 200 mm}");
    s->allow_only({"width", "height", "thickness"});
    if (auto v = s->optional("width")) mix.specimen.width = v->quantity(D::length, ranges::member_length);
    if (auto v = s->optional("height")) mix.specimen.height = v->quantity(D::length, ranges::member_length);
    if (auto v = s->optional("thickness")) mix.specimen.thickness = v->quantity(D::length, ranges::member_length);
  }
  {
    const double d = mix.specimen.triangular ? mix.specimen.diameter : mix.specimen.sizes.largest();
    // Grips of one largest diameter at each end and a gauge over the middle half need room.
    if (mix.specimen.width < 5.0 * d || mix.specimen.height < 8.0 * d) {
      const Node where = root.has("specimen") ? root["specimen"] : (root.has("gravel") ? root["gravel"] : root);
      std::ostringstream o;
      o << "the specimen (" << mix.specimen.width * 1e3 << " mm x " << mix.specimen.height * 1e3
        << " mm) must be at least 5 gravel diameters wide and 8 high (largest diameter " << d * 1e3 << " mm)";
      where.fail(o.str());
    }
  }
  {
    const calibrate::SpecimenGeometry& g = mix.specimen;
    const Node where = root.has("specimen") ? root["specimen"] : (root.has("gravel") ? root["gravel"] : root);
    ranges::check_disc_count(where, g.width, g.height, g.triangular ? g.diameter : g.sizes.min_diameter);
  }
  if (auto s = root.optional("seeds")) {
    mix.seeds.clear();
    if (s->is_sequence()) {
      for (const Node& k : s->items()) {
        const int64_t v = k.integer(0, ranges::kMaxSeed);
        // Each seed is one packing and one group in NAME.curves.h5: the same seed twice
        // would average a packing with itself and collide in the file after the whole fit.
        for (const uint64_t earlier : mix.seeds)
          if (earlier == static_cast<uint64_t>(v)) k.fail("expected seeds that differ, got " + k.text() + " twice");
        mix.seeds.push_back(static_cast<uint64_t>(v));
      }
      if (mix.seeds.empty()) s->fail("expected at least one seed");
    } else {
      const int64_t n = s->integer(1, 100);  // a count, or a list of seeds
      for (int64_t k = 1; k <= n; ++k) mix.seeds.push_back(static_cast<uint64_t>(k));
    }
  }
  if (auto m = root.optional("model")) read_model(*m, mix);
  if (auto p = root.optional("priority")) {
    const std::string w = p->choice({"both", "compressive", "tensile"});
    mix.priority = w == "compressive" ? calibrate::Priority::compressive
                   : w == "tensile"   ? calibrate::Priority::tensile
                                      : calibrate::Priority::both;
  }
  return mix;
}

}  // namespace

calibrate::Mix load_mix_file(const std::string& path) { return read_mix(Node::load_file(path)); }

calibrate::Mix parse_mix(const std::string& text, const std::string& name) {
  return read_mix(Node::load_string(text, name));
}

}  // namespace mdem::app
