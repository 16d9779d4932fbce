// report.pdf with cairo's PDF surface: facts and damage table as text, the stage panels, the time histories.
#include <cairo-pdf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mdem/input_error.hpp"
#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

constexpr double page_w = 595.28, page_h = 841.89, margin = 40;  // A4 in points
constexpr double min_panel_scale = 0.5;  // pt per panel pixel: the panels' 12 px captions stay ≥ 6 pt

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

// "0.5 %: FEMA 356 ...; 1 %: ..." for the bounds of one measure.
std::string basis_text(const std::array<double, 4>& b, const std::array<const char*, 4>& basis) {
  std::string out;
  for (std::size_t k = 0; k < 4; ++k) out += (k ? "; " : "") + num(100 * b[k], "%.3g") + " %: " + basis[k];
  return out;
}

class Page {
 public:
  explicit Page(cairo_t* cr) : cr_(cr) {}
  // A paragraph wrapped at spaces to the page's width (a word longer than the line is broken
  // where it reaches the edge), so no text runs off the page.
  void text(const std::string& s, double size = 10, bool bold = false, double x = margin) {
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    const double width = page_w - margin - x;
    for (const std::string& line : wrap(s, width)) {
      if (y_ + size * 1.4 > page_h - margin) next();
      cairo_set_source_rgb(cr_, 0, 0, 0);
      y_ += size * 1.4;
      cairo_move_to(cr_, x, y_);
      cairo_show_text(cr_, line.c_str());
    }
  }
  // Lines of `s` no wider than `width` in the current font.
  std::vector<std::string> wrap(const std::string& s, double width) const {
    std::vector<std::string> lines;
    std::string line;
    auto fits = [&](const std::string& t) {
      cairo_text_extents_t e;
      cairo_text_extents(cr_, t.c_str(), &e);
      return e.x_advance <= width;
    };
    std::size_t k = 0;
    while (k < s.size()) {
      const std::size_t end = std::min(s.find(' ', k), s.size());
      std::string word = s.substr(k, end - k);
      k = end + 1;
      const std::string joined = line.empty() ? word : line + " " + word;
      if (fits(joined)) {
        line = joined;
        continue;
      }
      if (!line.empty()) lines.push_back(line);
      line.clear();
      while (!word.empty() && !fits(word)) {  // a word wider than the line: cut it (UTF-8 safe)
        std::size_t cut = word.size();
        while (cut > 1 && !fits(word.substr(0, cut))) {
          --cut;
          while (cut > 1 && (static_cast<unsigned char>(word[cut]) & 0xC0) == 0x80) --cut;
        }
        lines.push_back(word.substr(0, cut));
        word = word.substr(cut);
      }
      line = word;
    }
    if (!line.empty() || lines.empty()) lines.push_back(line);
    return lines;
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
              ", peak base shear " + (s.peak_base_shear ? num(*s.peak_base_shear / 1000) + " kN" : std::string("-")) +
              ", peak top displacement " +
              (s.peak_top_displacement ? num(1000 * *s.peak_top_displacement, "%.3g") + " mm" : std::string("-")));
    page.text(std::string("damage state: ") + to_string(s.state) + " (by damage index " + to_string(s.state_by_index) +
              ", by drift " + (s.state_by_drift ? to_string(*s.state_by_drift) : "-") + ")");
    page.gap(6);
    const std::vector<double> xs = {0, 150, 200, 260, 310, 360, 430};
    page.row({"division", "discs", "springs", "tension", "shear", "damage", "state"}, xs, 9, true);
    std::string supports;
    for (const DivisionDamage& d : s.divisions) {
      if (d.support) {
        supports += (supports.empty() ? "" : ", ") + d.name;
        continue;
      }
      page.row({d.name, std::to_string(d.particles), std::to_string(d.bonds), std::to_string(d.cracks_tension),
                std::to_string(d.cracks_shear), num(100 * d.damage_index, "%.3g") + " %", to_string(d.state)},
               xs);
    }
    if (!supports.empty()) page.text("Supports, not members (left out above): " + supports, 8);
    page.gap(6);
    page.text("Thresholds on damage index: " + threshold_text(damage_thresholds.damage_index), 8);
    page.text("Basis: " + basis_text(damage_thresholds.damage_index, damage_threshold_basis.damage_index), 8);
    page.text("Thresholds on max drift: " + threshold_text(damage_thresholds.drift), 8);
    page.text("Basis: " + basis_text(damage_thresholds.drift, damage_threshold_basis.drift) +
                  ". FEMA 356's values are indicative, not acceptance criteria.",
              8);

    // Stage panels: per kind of panel a block of rows, as many stages side by side as fit with
    // the panels' 11–12 px text at 6 pt or more (scale ≥ 0.5 pt/px); wide runs take more rows.
    if (!r.stages.empty()) {
      const double avail_w = page_w - 2 * margin, avail_h = page_h - 2 * margin - 40;
      const std::size_t fit = static_cast<std::size_t>(std::max(1.0, std::floor(avail_w / (r.view.width * min_panel_scale))));
      const std::size_t cols = std::min(r.stages.size(), fit);
      const double cell_w = avail_w / static_cast<double>(cols);
      double scale = std::min({cell_w / r.view.width, avail_h / r.view.height, 1.0});
      // A tall run whose rows just miss two to a page: shrink to two rows (each with its
      // panel title and gaps) as long as the text stays at min_panel_scale or more.
      const double two_rows = (page_h - 2 * margin - 2 * (7 + 13)) / (2.0 * r.view.height);
      if (scale > two_rows && two_rows >= min_panel_scale && (page_h - 2 * margin) / (scale * r.view.height + 20) < 2)
        scale = two_rows;
      const double cell_h = r.view.height * scale;
      page.next();
      page.text("Stages: " + s.label, 12, true);
      for (Panel p : all_panels) {
        if (!r.panel_notes[static_cast<std::size_t>(p)].empty() && r.panels[0][static_cast<std::size_t>(p)].png.empty())
          continue;
        if (page.y() + cell_h + 16 > page_h - margin) page.next();
        page.text(panel_title(p), 9, true);
        for (std::size_t first = 0; first < r.stages.size(); first += cols) {
          if (page.y() + cell_h + 4 > page_h - margin) page.next();
          const double y0 = page.y() + 3;
          for (std::size_t st = first; st < std::min(first + cols, r.stages.size()); ++st) {
            cairo_save(cr);
            cairo_translate(cr, margin + static_cast<double>(st - first) * cell_w, y0);
            cairo_scale(cr, scale, scale);
            cairo_rectangle(cr, 0, 0, r.view.width, r.view.height);
            cairo_clip(cr);
            // The PNG already written keeps the PDF small and quick to write; vectors only
            // when it is missing.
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
    }

    // Time histories: the report's plots (PNG) at the page's width, with their notes.
    bool first_plot = true;
    for (const PlotResult& pl : r.plots) {
      if (pl.png.empty()) continue;
      cairo_surface_t* img = cairo_image_surface_create_from_png((outdir + "/figures/" + pl.png).c_str());
      if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        continue;
      }
      const double w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
      const double scale = (page_w - 2 * margin) / w;
      if (first_plot) {
        page.next();
        page.text("Time histories: " + s.label, 12, true);
        first_plot = false;
      }
      if (page.y() + 14 + h * scale + 30 > page_h - margin) page.next();
      page.text(pl.title, 9, true);
      const double y0 = page.y() + 3;
      cairo_save(cr);
      cairo_translate(cr, margin, y0);
      cairo_scale(cr, scale, scale);
      cairo_set_source_surface(cr, img, 0, 0);
      cairo_paint(cr);
      cairo_restore(cr);
      cairo_surface_destroy(img);
      page.set_y(y0 + h * scale);
      if (!pl.note.empty()) page.text(pl.note, 7);
      page.gap(6);
    }
  }
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(path + ": cannot write (" + cairo_status_to_string(st) + ")");
}

}  // namespace mdem::reports
