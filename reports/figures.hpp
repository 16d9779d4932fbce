// Stage figures of the paper's §4 drawn with cairo: particle, remaining pore-spring,
// velocity and normal compressive force distributions of one frame.
#pragma once
#include <cairo.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "reports/run_file.hpp"

namespace mdem::reports {

struct Rgb {
  uint8_t r, g, b;
};
// Cracked pore-springs by cause (bond_state 1 and 2), and intact ones.
inline constexpr Rgb tension_colour{214, 39, 40};   // #d62728 red
inline constexpr Rgb shear_colour{31, 119, 180};    // #1f77b4 blue
inline constexpr Rgb intact_colour{90, 90, 90};     // #5a5a5a grey
inline constexpr Rgb support_colour{80, 80, 80};    // #505050 supporting discs
inline constexpr Rgb force_colour{20, 20, 20};      // #141414 compressive force lines
Rgb division_colour(std::size_t division);           // fill of the particle panel
Rgb speed_colour(double fraction);                   // viridis-like map of |v|/|v|max in [0,1]

enum class Panel { particles, springs, velocity, force };
inline constexpr Panel all_panels[] = {Panel::particles, Panel::springs, Panel::velocity, Panel::force};
const char* panel_name(Panel p);   // file stem: particles, springs, velocity, force
const char* panel_title(Panel p);  // "particle distribution", ...

// World (x, z) → image pixels. One view per run, fitted to all discs at t=0 plus a margin,
// so that every stage of a run is drawn at the same place and scale. Below the drawing a
// key band holds the scale bar in metres and the panel's colour bar or line-width key.
// Text is drawn at fixed pixel sizes (12 px caption, 11 px key), so the page shows the
// images at their own size (wide ones wrap) instead of shrinking them.
struct View {
  double x_min = 0, z_max = 0;  // m, world point at the drawing's top-left
  double scale = 1;             // px per m
  int width = 1, height = 1;    // px, whole image
  int header = 22;              // px, caption band above the drawing
  int footer = 46;              // px, key band below the drawing
  double px(double x) const { return (x - x_min) * scale; }
  double py(double z) const { return header + (z_max - z) * scale; }
};
inline constexpr int view_min_width = 320;  // px: room for the scale bar and a colour bar side by side
View make_view(const RunFile& run, int max_px = 640);

// The scale bar's length: the largest 1, 2 or 5 × 10^k m not longer than `at_most` m.
double scale_bar_length(double at_most);

// What one frame needs for its panels.
struct FrameData {
  std::size_t frame = 0;
  double time = 0;
  std::vector<double> position, velocity;  // [2N]; velocity empty when not written
  // Mean velocity of the discs of support group "ground" in this frame (m/s): the panels show
  // velocity relative to it. has_ground false (and 0) when the run has no "ground" supports.
  bool has_ground = false;
  double ground_vx = 0, ground_vz = 0;
  std::vector<uint8_t> bond_state;         // [M]
  std::vector<double> bond_force;          // [M] N, compression positive; may be empty
  FrameContacts contacts;
};
FrameData load_frame(const RunFile& run, std::size_t f, bool with_forces = true);

// Colour and width scales shared by the panels of one run so that stages compare.
struct PanelScales {
  double speed_max = 0;  // m/s, |v − v_ground|
  double force_max = 0;  // N
};
void widen_scales(PanelScales& s, const RunFile& run, const FrameData& d);

// Draws a panel onto any cairo surface whose user space is the view's pixels.
void draw_panel(cairo_t* cr, const RunFile& run, const FrameData& d, Panel p, const View& v,
                const PanelScales& scales, const std::string& caption);
void write_panel_png(const std::string& path, const RunFile& run, const FrameData& d, Panel p,
                     const View& v, const PanelScales& scales, const std::string& caption);
void write_panel_svg(const std::string& path, const RunFile& run, const FrameData& d, Panel p,
                     const View& v, const PanelScales& scales, const std::string& caption);

}  // namespace mdem::reports
