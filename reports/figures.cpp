// Stage panels with cairo (paper §4, Figs. 4–10): discs, pore-springs and cracks, velocity, force.
#include "reports/figures.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <unordered_map>

#include "mdem/input_error.hpp"

namespace mdem::reports {
namespace {

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
}

// Compressive normal force per disc pair: pore-spring + contact, summed when both act on
// the same pair. Sorted by pair so that drawings (and SVG bytes) do not depend on hash order.
std::vector<std::pair<uint64_t, double>> pair_forces(const RunFile& run, const FrameData& d) {
  std::unordered_map<uint64_t, double> pair_force;
  auto key = [](int32_t a, int32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
  };
  for (std::size_t b = 0; b < d.bond_force.size(); ++b)
    if (d.bond_force[b] > 0 && std::isfinite(d.bond_force[b]))
      pair_force[key(run.bond_i()[b], run.bond_j()[b])] += d.bond_force[b];
  for (std::size_t c = 0; c < d.contacts.i.size(); ++c)
    if (d.contacts.normal_force[c] > 0 && std::isfinite(d.contacts.normal_force[c]))
      pair_force[key(d.contacts.i[c], d.contacts.j[c])] += d.contacts.normal_force[c];
  std::vector<std::pair<uint64_t, double>> sorted(pair_force.begin(), pair_force.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

Rgb darker(Rgb c) {
  return {static_cast<uint8_t>(c.r * 0.6), static_cast<uint8_t>(c.g * 0.6), static_cast<uint8_t>(c.b * 0.6)};
}

std::string format_value(double v, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %s", v, unit);
  return buf;
}

void disc(cairo_t* cr, const View& v, double x, double z, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, v.px(x), v.py(z), std::max(r * v.scale, 0.5), 0, 2 * std::numbers::pi);
}

void draw_supports(cairo_t* cr, const RunFile& run, const FrameData& d, const View& v, Rgb colour) {
  const auto& sup = run.support();
  for (std::size_t i = 0; i < run.particle_count(); ++i)
    if (sup[i] != 0) disc(cr, v, d.position[2 * i], d.position[2 * i + 1], run.radius()[i]);
  set_colour(cr, colour);
  cairo_fill(cr);
}

void draw_particles(cairo_t* cr, const RunFile& run, const FrameData& d, const View& v) {
  const auto& sup = run.support();
  const double outline = run.particle_count() ? std::clamp(0.08 * v.scale * run.radius()[0], 0.2, 1.0) : 0.5;
  for (std::size_t i = 0; i < run.particle_count(); ++i) {
    const Rgb fill = sup[i] ? support_colour : division_colour(static_cast<std::size_t>(run.particle_division()[i]));
    disc(cr, v, d.position[2 * i], d.position[2 * i + 1], run.radius()[i]);
    set_colour(cr, fill);
    cairo_fill_preserve(cr);
    set_colour(cr, darker(fill));
    cairo_set_line_width(cr, outline);
    cairo_stroke(cr);
  }
}

// Intact pore-springs as thin lines between the current centres (the paper's "remaining
// mortar"); a cracked one as a short stroke across the bond at its midpoint, which is where
// the crack runs, coloured by cause.
void draw_springs(cairo_t* cr, const RunFile& run, const FrameData& d, const View& v) {
  draw_supports(cr, run, d, v, {200, 200, 200});
  const auto& bi = run.bond_i();
  const auto& bj = run.bond_j();
  const auto& p = d.position;
  // Reinforcement (divisions named rebar... or stirrup...) in bold, as the paper's Fig. 9 draws it.
  std::vector<uint8_t> bold(run.division_count(), 0);
  for (std::size_t k = 0; k < run.division_count(); ++k) bold[k] = run.division_names()[k].rfind("rebar", 0) == 0 || run.division_names()[k].rfind("stirrup", 0) == 0;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (uint8_t pass : {uint8_t{0}, uint8_t{1}}) {
    bool any = false;
    for (std::size_t b = 0; b < run.bond_count(); ++b) {
      if (d.bond_state[b] != 0 || bold[static_cast<std::size_t>(run.bond_division()[b])] != pass) continue;
      cairo_move_to(cr, v.px(p[2 * bi[b]]), v.py(p[2 * bi[b] + 1]));
      cairo_line_to(cr, v.px(p[2 * bj[b]]), v.py(p[2 * bj[b] + 1]));
      any = true;
    }
    if (!any) continue;
    cairo_set_line_width(cr, pass ? 2.0 : 0.6);
    set_colour(cr, pass ? Rgb{0, 0, 0} : intact_colour);
    cairo_stroke(cr);
  }

  cairo_set_line_width(cr, 2.5);
  for (uint8_t cause : {uint8_t{1}, uint8_t{2}, uint8_t{3}}) {
    bool any = false;
    for (std::size_t b = 0; b < run.bond_count(); ++b) {
      const uint8_t s = d.bond_state[b];
      if (s == 0 || (cause < 3 && s != cause) || (cause == 3 && s <= 2)) continue;
      const double xi = v.px(p[2 * bi[b]]), zi = v.py(p[2 * bi[b] + 1]);
      const double xj = v.px(p[2 * bj[b]]), zj = v.py(p[2 * bj[b] + 1]);
      const double len = std::hypot(xj - xi, zj - zi);
      if (len <= 0) continue;
      const double half = std::max(0.3 * len, 3.0);
      const double nx = -(zj - zi) / len, nz = (xj - xi) / len;  // across the bond
      const double mx = 0.5 * (xi + xj), mz = 0.5 * (zi + zj);
      cairo_move_to(cr, mx - half * nx, mz - half * nz);
      cairo_line_to(cr, mx + half * nx, mz + half * nz);
      any = true;
    }
    if (!any) continue;
    set_colour(cr, cause == 1 ? tension_colour : cause == 2 ? shear_colour : Rgb{150, 0, 150});
    cairo_stroke(cr);
  }
}

void draw_velocity(cairo_t* cr, const RunFile& run, const FrameData& d, const View& v, const PanelScales& s) {
  const std::size_t N = run.particle_count();
  const double vmax = s.speed_max > 0 ? s.speed_max : 1.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double speed = std::hypot(d.velocity[2 * i] - d.ground_vx, d.velocity[2 * i + 1] - d.ground_vz);
    disc(cr, v, d.position[2 * i], d.position[2 * i + 1], run.radius()[i]);
    set_colour(cr, run.support()[i] ? support_colour : speed_colour(speed / vmax));
    cairo_fill(cr);
  }
  // Arrows on a subset (at most ~400), longest = 4 mean radii, to show direction.
  double rmean = 0;
  for (double r : run.radius()) rmean += r;
  rmean /= std::max<std::size_t>(N, 1);
  const std::size_t stride = std::max<std::size_t>(1, N / 400);
  const double len_max = 4 * rmean * v.scale;
  cairo_set_line_width(cr, 0.8);
  set_colour(cr, {0, 0, 0});
  for (std::size_t i = 0; i < N; i += stride) {
    const double vx = d.velocity[2 * i] - d.ground_vx, vz = d.velocity[2 * i + 1] - d.ground_vz;
    const double speed = std::hypot(vx, vz);
    if (speed < 0.05 * vmax || s.speed_max <= 0) continue;
    const double L = len_max * speed / vmax;
    const double x0 = v.px(d.position[2 * i]), z0 = v.py(d.position[2 * i + 1]);
    const double ux = vx / speed, uz = -vz / speed;  // image z points down
    const double x1 = x0 + L * ux, z1 = z0 + L * uz;
    const double head = std::min(0.35 * L, 5.0);
    cairo_move_to(cr, x0, z0);
    cairo_line_to(cr, x1, z1);
    cairo_move_to(cr, x1 - head * (ux - 0.5 * uz), z1 - head * (uz + 0.5 * ux));
    cairo_line_to(cr, x1, z1);
    cairo_line_to(cr, x1 - head * (ux + 0.5 * uz), z1 - head * (uz - 0.5 * ux));
    cairo_stroke(cr);
  }
}

// Line width of the largest compressive force: 0.4 mean disc diameters, at least 1.5 px.
double force_width_max(const RunFile& run, const View& v) {
  double rmean = 0;
  for (double r : run.radius()) rmean += r;
  rmean /= std::max<std::size_t>(run.particle_count(), 1);
  return std::max(0.8 * rmean * v.scale, 1.5);
}
double force_width(double f, double f_max, double w_max) { return std::max(w_max * f / f_max, 0.25); }

// Compressive normal force per disc pair as a line between centres, width ∝ force.
void draw_force(cairo_t* cr, const RunFile& run, const FrameData& d, const View& v, const PanelScales& s) {
  const std::size_t N = run.particle_count();
  for (std::size_t i = 0; i < N; ++i) disc(cr, v, d.position[2 * i], d.position[2 * i + 1], run.radius()[i]);
  set_colour(cr, {232, 232, 232});
  cairo_fill(cr);
  draw_supports(cr, run, d, v, {170, 170, 170});
  if (s.force_max <= 0) return;
  const double w_max = force_width_max(run, v);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  set_colour(cr, force_colour);
  for (const auto& [k, f] : pair_forces(run, d)) {
    if (f < 0.005 * s.force_max) continue;
    const auto i = static_cast<std::size_t>(k >> 32), j = static_cast<std::size_t>(k & 0xffffffffu);
    cairo_set_line_width(cr, force_width(f, s.force_max, w_max));
    cairo_move_to(cr, v.px(d.position[2 * i]), v.py(d.position[2 * i + 1]));
    cairo_line_to(cr, v.px(d.position[2 * j]), v.py(d.position[2 * j + 1]));
    cairo_stroke(cr);
  }
}

void key_text(cairo_t* cr, double x, double y, const std::string& text, bool centred = false) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, centred ? x - 0.5 * e.x_advance : x, y);
  cairo_show_text(cr, text.c_str());
}

std::string tick_number(double v) {
  char buf[32];
  // Whole numbers up to 6 digits as they are (1110, not 1.11e+03); others with 3 significant digits.
  if (std::abs(v) >= 1000 && std::abs(v) < 1e6) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The key band below the drawing: a scale bar in metres on the left; on the right the velocity
// panel's colour bar (0, half, |v − v_ground|max with the unit) or the force panel's line widths
// for the largest force, its half and its quarter, in kN.
void draw_key(cairo_t* cr, const RunFile& run, const FrameData& d, Panel p, const View& v, const PanelScales& s) {
  const double y0 = v.height - v.footer;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);

  const double left = 8, room = 0.32 * v.width - left;
  const double length = scale_bar_length(room / v.scale);
  if (length > 0) {
    const double w = length * v.scale, yb = y0 + 24;
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, left, yb - 3, w, 6);
    cairo_stroke(cr);
    cairo_rectangle(cr, left, yb - 3, 0.5 * w, 6);
    cairo_fill(cr);
    key_text(cr, left, y0 + 13, "scale");
    key_text(cr, left, yb + 16, "0", true);
    key_text(cr, left + w, yb + 16, tick_number(length) + " m", true);
  }

  const double x0 = 0.4 * v.width, x1 = v.width - 28;
  if (p == Panel::velocity && !d.velocity.empty()) {
    key_text(cr, x0, y0 + 13, d.has_ground ? "|v \u2212 v_ground| [m/s]" : "|v| [m/s]");
    const double yb = y0 + 18, h = 9;
    const int steps = 64;
    for (int k = 0; k < steps; ++k) {
      set_colour(cr, speed_colour((k + 0.5) / steps));
      cairo_rectangle(cr, x0 + (x1 - x0) * k / steps, yb, (x1 - x0) / steps + 0.5, h);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    for (double f : {0.0, 0.5, 1.0}) {
      const double x = x0 + f * (x1 - x0);
      cairo_move_to(cr, x, yb + h);
      cairo_line_to(cr, x, yb + h + 3);
      cairo_stroke(cr);
      key_text(cr, x, yb + h + 15, tick_number(f * s.speed_max), true);
    }
  } else if (p == Panel::force && s.force_max > 0) {
    key_text(cr, x0, y0 + 13, "line width: compressive force [kN]");
    const double w_max = force_width_max(run, v), seg = 16;
    double x = x0;  // samples one after the other, each followed by its label
    for (int k = 0; k < 3; ++k) {
      const double f = s.force_max / (1 << k);
      const std::string label = tick_number(f / 1000);
      set_colour(cr, force_colour);
      cairo_set_line_width(cr, force_width(f, s.force_max, w_max));
      cairo_move_to(cr, x, y0 + 27);
      cairo_line_to(cr, x + seg, y0 + 27);
      cairo_stroke(cr);
      key_text(cr, x + seg + 4, y0 + 31, label);
      cairo_text_extents_t e;
      cairo_text_extents(cr, label.c_str(), &e);
      x += seg + 4 + e.x_advance + 12;
    }
  }
}

void check(cairo_status_t st, const std::string& path) {
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(path + ": cannot write (" + cairo_status_to_string(st) + ")");
}

}  // namespace

Rgb division_colour(std::size_t division) {
  static constexpr Rgb palette[] = {{174, 199, 232}, {255, 187, 120}, {152, 223, 138}, {255, 152, 150},
                                    {197, 176, 213}, {196, 156, 148}, {247, 182, 210}, {219, 219, 141},
                                    {158, 218, 229}, {199, 199, 199}};
  return palette[division % (sizeof palette / sizeof palette[0])];
}

Rgb speed_colour(double f) {
  static constexpr Rgb stops[] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  f = std::clamp(std::isfinite(f) ? f : 1.0, 0.0, 1.0) * 4.0;
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(f), 3);
  const double t = f - static_cast<double>(k);
  auto mix = [t](uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::lround(a + t * (b - a))); };
  return {mix(stops[k].r, stops[k + 1].r), mix(stops[k].g, stops[k + 1].g), mix(stops[k].b, stops[k + 1].b)};
}

const char* panel_name(Panel p) {
  switch (p) {
    case Panel::particles: return "particles";
    case Panel::springs: return "springs";
    case Panel::velocity: return "velocity";
    case Panel::force: return "force";
  }
  return "panel";
}

const char* panel_title(Panel p) {
  switch (p) {
    case Panel::particles: return "particle distribution";
    case Panel::springs: return "remaining pore-springs (mortar) and cracks";
    case Panel::velocity: return "velocity distribution";
    case Panel::force: return "normal compressive force distribution";
  }
  return "";
}

View make_view(const RunFile& run, int max_px) {
  const auto& p = run.initial_position();
  const auto& r = run.radius();
  double x0 = 0, x1 = 1, z0 = 0, z1 = 1;
  for (std::size_t i = 0; i < run.particle_count(); ++i) {
    const double xl = p[2 * i] - r[i], xh = p[2 * i] + r[i], zl = p[2 * i + 1] - r[i], zh = p[2 * i + 1] + r[i];
    if (i == 0) {
      x0 = xl, x1 = xh, z0 = zl, z1 = zh;
    } else {
      x0 = std::min(x0, xl), x1 = std::max(x1, xh), z0 = std::min(z0, zl), z1 = std::max(z1, zh);
    }
  }
  const double margin = 0.04 * std::max(x1 - x0, z1 - z0);
  x0 -= margin, x1 += margin, z0 -= margin, z1 += margin;
  View v;
  v.scale = max_px / std::max(x1 - x0, z1 - z0);
  v.x_min = x0;
  v.z_max = z1;
  v.width = std::max(view_min_width, static_cast<int>(std::ceil((x1 - x0) * v.scale)));
  v.height = v.header + static_cast<int>(std::ceil((z1 - z0) * v.scale)) + v.footer;
  // Centre the drawing when the minimum width added room on the sides.
  v.x_min -= 0.5 * (v.width / v.scale - (x1 - x0));
  return v;
}

double scale_bar_length(double at_most) {
  if (!(at_most > 0) || !std::isfinite(at_most)) return 0;
  const double decade = std::pow(10.0, std::floor(std::log10(at_most)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= at_most * (1 + 1e-12)) return m * decade;
  return decade;
}

FrameData load_frame(const RunFile& run, std::size_t f, bool with_forces) {
  FrameData d;
  d.frame = f;
  d.time = run.frame_times().at(f);
  d.position = run.frame_position(f);
  d.bond_state = run.frame_bond_state(f);
  d.velocity = run.frame_velocity(f);
  if (!d.velocity.empty()) {
    // The ground supports move with the ground motion, so their mean velocity is the ground's.
    const auto& names = run.support_names();
    std::size_t n = 0;
    double sx = 0, sz = 0;
    for (std::size_t i = 0; i < run.particle_count(); ++i) {
      const int32_t g = run.support()[i];
      if (g <= 0 || static_cast<std::size_t>(g) > names.size() || names[static_cast<std::size_t>(g) - 1] != "ground") continue;
      sx += d.velocity[2 * i], sz += d.velocity[2 * i + 1], n += 1;
    }
    if (n > 0) d.has_ground = true, d.ground_vx = sx / static_cast<double>(n), d.ground_vz = sz / static_cast<double>(n);
  }
  if (with_forces) {
    d.bond_force = run.frame_bond_normal_force(f);
    d.contacts = run.frame_contacts(f);
  }
  return d;
}

void widen_scales(PanelScales& s, const RunFile& run, const FrameData& d) {
  for (std::size_t i = 0; i + 1 < d.velocity.size(); i += 2)
    if (std::isfinite(d.velocity[i]) && std::isfinite(d.velocity[i + 1]))
      s.speed_max = std::max(s.speed_max, std::hypot(d.velocity[i] - d.ground_vx, d.velocity[i + 1] - d.ground_vz));
  for (const auto& pf : pair_forces(run, d)) s.force_max = std::max(s.force_max, pf.second);
}

void draw_panel(cairo_t* cr, const RunFile& run, const FrameData& d, Panel p, const View& v,
                const PanelScales& scales, const std::string& caption) {
  cairo_save(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, 0, 0, v.width, v.height);
  cairo_fill(cr);
  cairo_rectangle(cr, 0, v.header, v.width, v.height - v.header - v.footer);
  cairo_clip(cr);
  std::string text = caption;
  switch (p) {
    case Panel::particles: draw_particles(cr, run, d, v); break;
    case Panel::springs: draw_springs(cr, run, d, v); break;
    case Panel::velocity:
      if (!d.velocity.empty()) draw_velocity(cr, run, d, v, scales);
      text += (text.empty() ? "" : "  ") + std::string(d.has_ground ? "|v \u2212 v_ground|max " : "|v|max ") +
              format_value(scales.speed_max, "m/s");
      break;
    case Panel::force:
      draw_force(cr, run, d, v, scales);
      text += (text.empty() ? "" : "  ") + std::string("Fmax ") + format_value(scales.force_max / 1000, "kN");
      break;
  }
  cairo_reset_clip(cr);
  draw_key(cr, run, d, p, v, scales);
  if (!text.empty()) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 4, v.header - 7);
    cairo_show_text(cr, text.c_str());
  }
  cairo_restore(cr);
}

void write_panel_png(const std::string& path, const RunFile& run, const FrameData& d, Panel p, const View& v,
                     const PanelScales& scales, const std::string& caption) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, v.width, v.height);
  cairo_t* cr = cairo_create(s);
  draw_panel(cr, run, d, p, v, scales, caption);
  cairo_destroy(cr);
  const cairo_status_t st = cairo_surface_write_to_png(s, path.c_str());
  cairo_surface_destroy(s);
  check(st, path);
}

void write_panel_svg(const std::string& path, const RunFile& run, const FrameData& d, Panel p, const View& v,
                     const PanelScales& scales, const std::string& caption) {
  cairo_surface_t* s = cairo_svg_surface_create(path.c_str(), v.width, v.height);
  cairo_t* cr = cairo_create(s);
  draw_panel(cr, run, d, p, v, scales, caption);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  const cairo_status_t st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  check(st, path);
}

}  // namespace mdem::reports
