// report.pdf with cairo's PDF surface: facts and damage table as text, then the stage panels.
#include <cairo-pdf.h>

#include <algorithm>
#include <cstdio>

#include "mdem/input_error.hpp"
#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

constexpr double page_w = 595.28, page_h = 841.89, margin = 40;  // A4 in points

std::string num(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "none < 0.5 %, slight < 5 %, ..., collapse >= 40 %"
std::string threshold_text(const std::array<double, 4>& b) {
  std::string out;
  for (std::size_t k = 0; k < 4; ++k)
    out += std::string(to_string(static_cast<DamageState>(k))) + " < " + num(100 * b[k], "%.3g") + " %, ";
  return out + "collapse >= " + num(100 * b[3], "%.3g") + " %";
}

class Page {
 public:
  explicit Page(cairo_t* cr) : cr_(cr) {}
  void text(const std::string& s, double size = 10, bool bold = false, double x = margin) {
    if (y_ + size * 1.4 > page_h - margin) next();
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_set_source_rgb(cr_, 0, 0, 0);
    y_ += size * 1.4;
    cairo_move_to(cr_, x, y_);
    cairo_show_text(cr_, s.c_str());
  }
  // Columns at fixed x offsets.
  void row(const std::vector<std::string>& cells, const std::vector<double>& xs, double size = 9, bool bold = false) {
    if (y_ + size * 1.4 > page_h - margin) next();
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_set_source_rgb(cr_, 0, 0, 0);
    y_ += size * 1.4;
    for (std::size_t k = 0; k < cells.size() && k < xs.size(); ++k) {
      cairo_move_to(cr_, margin + xs[k], y_);
      cairo_show_text(cr_, cells[k].c_str());
    }
  }
  void gap(double h) { y_ += h; }
  double y() const { return y_; }
  void set_y(double y) { y_ = y; }
  void next() {
    cairo_show_page(cr_);
    y_ = margin;
  }

 private:
  cairo_t* cr_;
  double y_ = margin;
};

}  // namespace

void write_pdf(const std::string& path, const std::string& outdir, const std::vector<RunReport>& runs) {
  cairo_surface_t* surface = cairo_pdf_surface_create(path.c_str(), page_w, page_h);
  cairo_t* cr = cairo_create(surface);
  Page page(cr);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunReport& r = runs[k];
    const RunSummary& s = r.summary;
    const RunMeta& m = r.run->meta();
    if (k > 0) page.next();
    page.text("mdem report: " + s.label, 15, true);
    page.gap(4);
    page.text("run file: " + s.file);
    page.text("status: " + (m.status.empty() ? std::string("(not recorded)") : m.status) +
              (s.complete ? " (complete)" : " (INCOMPLETE)"));
    page.text("time reached " + num(s.time_reached) + " s of " + num(m.end_time) + " s, " + std::to_string(m.steps) +
              " steps of " + num(m.dt) + " s" + (m.dt_criterion.empty() ? "" : " (" + m.dt_criterion + ")"));
    page.text(std::to_string(s.particles) + " discs, " + std::to_string(s.bonds) + " pore-springs, " +
              std::to_string(s.frames) + " frames; structure " + num(s.structure_width) + " m x " +
              num(s.structure_height) + " m");
    page.gap(8);
    page.text("Damage", 12, true);
    page.text("broken pore-springs: " + std::to_string(s.cracks_tension) + " by tension (red), " +
              std::to_string(s.cracks_shear) + " by shear (blue)");
    page.text("damage index " + num(100 * s.damage_index, "%.3g") + " %, crack density " + num(s.crack_density) + " /m2");
    page.text("max drift " + (s.max_drift ? num(100 * *s.max_drift, "%.3g") + " %" : std::string("-")) +
              ", residual drift " + (s.residual_drift ? num(100 * *s.residual_drift, "%.3g") + " %" : std::string("-")) +
              ", peak base shear " + (s.peak_base_shear ? num(*s.peak_base_shear / 1000) + " kN" : std::string("-")));
    page.text(std::string("damage state: ") + to_string(s.state) + " (by damage index " + to_string(s.state_by_index) +
              ", by drift " + (s.state_by_drift ? to_string(*s.state_by_drift) : "-") + ")");
    page.gap(6);
    const std::vector<double> xs = {0, 150, 200, 260, 310, 360, 430};
    page.row({"division", "discs", "springs", "tension", "shear", "damage", "state"}, xs, 9, true);
    for (const DivisionDamage& d : s.divisions)
      page.row({d.name, std::to_string(d.particles), std::to_string(d.bonds), std::to_string(d.cracks_tension),
                std::to_string(d.cracks_shear), num(100 * d.damage_index, "%.3g") + " %", to_string(d.state)},
               xs);
    page.gap(6);
    page.text("Thresholds on damage index: " + threshold_text(damage_thresholds.damage_index), 8);
    page.text("Thresholds on max drift: " + threshold_text(damage_thresholds.drift), 8);

    // Stage panels: one row per kind of panel, one column per stage, scaled to the page.
    if (r.stages.empty()) continue;
    const double cell_w = (page_w - 2 * margin) / static_cast<double>(r.stages.size());
    const double scale = std::min(cell_w / r.view.width, (page_h - 2 * margin - 40) / 4.0 / r.view.height);
    const double cell_h = r.view.height * scale;
    page.next();
    page.text("Stages: " + s.label, 12, true);
    for (Panel p : all_panels) {
      if (!r.panel_notes[static_cast<std::size_t>(p)].empty() && r.panels[0][static_cast<std::size_t>(p)].png.empty())
        continue;
      if (page.y() + cell_h + 16 > page_h - margin) page.next();
      page.text(panel_title(p), 9, true);
      const double y0 = page.y() + 3;
      for (std::size_t st = 0; st < r.stages.size(); ++st) {
        cairo_save(cr);
        cairo_translate(cr, margin + st * cell_w, y0);
        cairo_scale(cr, scale, scale);
        cairo_rectangle(cr, 0, 0, r.view.width, r.view.height);
        cairo_clip(cr);
        // The PNG already written (≈360 dpi at this size) keeps the PDF small and quick
        // to write; vectors only when it is missing.
        const std::string& png = r.panels[st][static_cast<std::size_t>(p)].png;
        cairo_surface_t* img = png.empty() ? nullptr : cairo_image_surface_create_from_png((outdir + "/" + png).c_str());
        if (img && cairo_surface_status(img) == CAIRO_STATUS_SUCCESS) {
          cairo_set_source_surface(cr, img, 0, 0);
          cairo_paint(cr);
        } else {
          const FrameData d = load_frame(*r.run, r.stages[st].frame, p == Panel::force);
          draw_panel(cr, *r.run, d, p, r.view, r.scales,
                     "stage " + std::to_string(st + 1) + ", t = " + num(r.stages[st].time) + " s");
        }
        if (img) cairo_surface_destroy(img);
        cairo_restore(cr);
      }
      page.set_y(y0 + cell_h + 4);
    }
  }
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(path + ": cannot write (" + cairo_status_to_string(st) + ")");
}

}  // namespace mdem::reports
