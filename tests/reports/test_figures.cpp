// Stage panels put the right colours at the right pixels (read back from the PNG).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cairo.h>

#include <filesystem>

#include "reports/figures.hpp"
#include "reports/run_file.hpp"
#include "run_h5.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

struct Png {
  cairo_surface_t* s;
  explicit Png(const std::string& path) : s(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(s); }
  bool ok() const { return cairo_surface_status(s) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s); }
  int height() const { return cairo_image_surface_get_height(s); }
  Rgb at(double x, double y) const {
    cairo_surface_flush(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    const auto px = static_cast<int>(x), py = static_cast<int>(y);  // the pixel containing (x, y)
    const auto v = *reinterpret_cast<const uint32_t*>(data + py * stride + 4 * px);
    return {static_cast<uint8_t>((v >> 16) & 0xff), static_cast<uint8_t>((v >> 8) & 0xff), static_cast<uint8_t>(v & 0xff)};
  }
};

::testing::AssertionResult near(Rgb got, Rgb want, int tol) {
  if (std::abs(got.r - want.r) <= tol && std::abs(got.g - want.g) <= tol && std::abs(got.b - want.b) <= tol)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got (" << int(got.r) << "," << int(got.g) << "," << int(got.b) << ") want ("
                                       << int(want.r) << "," << int(want.g) << "," << int(want.b) << ")";
}

class ThreeDiscs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("mdem_reports_fig_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    test::write_run((dir / "run.h5").string(), test::three_disc_run());
    run = std::make_unique<RunFile>((dir / "run.h5").string());
    view = make_view(*run);
  }
  // Pixel coordinates of the midpoint of bond b in frame f.
  std::pair<double, double> midpoint(std::size_t b, std::size_t f) const {
    const auto p = run->frame_position(f);
    const auto i = run->bond_i()[b], j = run->bond_j()[b];
    return {view.px(0.5 * (p[2 * i] + p[2 * j])), view.py(0.5 * (p[2 * i + 1] + p[2 * j + 1]))};
  }
  std::string draw(Panel p, std::size_t f) {
    const std::string path = (dir / (std::string(panel_name(p)) + std::to_string(f) + ".png")).string();
    FrameData d = load_frame(*run, f);
    PanelScales s;
    widen_scales(s, *run, d);
    write_panel_png(path, *run, d, p, view, s, "t");
    return path;
  }
  fs::path dir;
  std::unique_ptr<RunFile> run;
  View view;
};

TEST_F(ThreeDiscs, BrokenSpringsInCauseColourAtTheirMidpoint) {
  const Png png(draw(Panel::springs, 1));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), view.width);
  EXPECT_EQ(png.height(), view.height);
  // Bond 0–1 is horizontal; its crack stroke (2.5 px wide, vertical) covers the pixel fully.
  auto [x01, y01] = midpoint(0, 1);
  EXPECT_TRUE(near(png.at(x01, y01), tension_colour, 0));
  // Bond 0–2 is at 60°: the diagonal stroke may blend at the pixel's corners, so a margin.
  auto [x02, y02] = midpoint(1, 1);
  EXPECT_TRUE(near(png.at(x02, y02), shear_colour, 40));
  // Bond 1–2 is intact: a thin grey line, neither red nor blue.
  auto [x12, y12] = midpoint(2, 1);
  const Rgb c = png.at(x12, y12);
  EXPECT_LT(std::abs(c.r - c.b), 20);
  EXPECT_LT(c.r, 250);  // something is drawn there
}

TEST_F(ThreeDiscs, IntactFrameHasNoCrackColour) {
  const Png png(draw(Panel::springs, 0));
  ASSERT_TRUE(png.ok());
  auto [x, y] = midpoint(0, 0);
  const Rgb c = png.at(x, y);
  EXPECT_FALSE(near(c, tension_colour, 60));
  EXPECT_LT(std::abs(c.r - c.g), 20);  // grey line (anti-aliased)
}

TEST_F(ThreeDiscs, ParticlesInDivisionColourAndEmptyBackground) {
  const Png png(draw(Panel::particles, 0));
  ASSERT_TRUE(png.ok());
  const auto p = run->initial_position();
  EXPECT_TRUE(near(png.at(view.px(p[0]), view.py(p[1])), division_colour(0), 0));
  EXPECT_TRUE(near(png.at(2, view.height - 2), {255, 255, 255}, 0));
}

TEST_F(ThreeDiscs, ForceLineOnTheCompressedBondOnly) {
  // Frame 1: bond 1–2 carries 50 N in compression, the others none.
  const Png png(draw(Panel::force, 1));
  ASSERT_TRUE(png.ok());
  auto [x12, y12] = midpoint(2, 1);
  EXPECT_TRUE(near(png.at(x12, y12), force_colour, 10));
  auto [x01, y01] = midpoint(0, 1);
  EXPECT_FALSE(near(png.at(x01, y01), force_colour, 60));
}

TEST_F(ThreeDiscs, VelocityColourScalesWithSpeed) {
  // Frame 1: disc 1 moves at 0.1 m/s, disc 2 at 0.2 m/s (the maximum), disc 0 rests.
  const Png png(draw(Panel::velocity, 1));
  ASSERT_TRUE(png.ok());
  const auto p = run->initial_position();
  // Sample off-centre, away from the arrows that start at the centres.
  const double off = 0.6 * 0.05 * view.scale;
  EXPECT_TRUE(near(png.at(view.px(p[0]) - off, view.py(p[1])), speed_colour(0.0), 0));
  EXPECT_TRUE(near(png.at(view.px(p[4]) - off, view.py(p[5]) + off / 2), speed_colour(1.0), 0));
}

// Pixels of the key band that are not background: the tick labels' glyphs.
int inked(const Png& png, int x0, int x1, int y0, int y1) {
  int n = 0;
  for (int y = std::max(y0, 0); y < std::min(y1, png.height()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, png.width()); ++x) {
      const Rgb c = png.at(x, y);
      n += c.r < 128 && c.g < 128 && c.b < 128;
    }
  return n;
}

// Below the drawing: a scale bar (half filled) whose length is a round number of metres, and
// the velocity panel's colour bar from speed_colour(0) to speed_colour(1) with numbers under
// its ends and middle.
TEST_F(ThreeDiscs, KeyBandHasAScaleBarAndAVelocityColourBarWithNumbers) {
  const Png png(draw(Panel::velocity, 1));
  ASSERT_TRUE(png.ok());
  EXPECT_GE(view.width, view_min_width);
  const double y0 = view.height - view.footer;
  // Scale bar: the triangle's view is ~0.23 m wide over ≥ 320 px; the bar is ≤ 32 % of the width.
  const double len = scale_bar_length((0.32 * view.width - 8) / view.scale);
  ASSERT_GT(len, 0);
  const double w = len * view.scale;
  EXPECT_GT(w, 0.32 * view.width / 2.5 - 8);  // a 1-2-5 step is at most 2.5× short of the room
  EXPECT_TRUE(near(png.at(8 + 0.25 * w, y0 + 24), {0, 0, 0}, 30));        // filled half
  EXPECT_TRUE(near(png.at(8 + 0.75 * w, y0 + 24), {255, 255, 255}, 30));  // open half
  EXPECT_GT(inked(png, static_cast<int>(8 + w) - 20, static_cast<int>(8 + w) + 30, static_cast<int>(y0) + 30,
                  view.height),
            5);  // "… m" under its end

  const double x0 = 0.4 * view.width, x1 = view.width - 28, yb = y0 + 18 + 4;
  for (int bin : {6, 32, 57}) {  // the bar is 64 steps of colour; sample their centres
    const double f = (bin + 0.5) / 64;
    EXPECT_TRUE(near(png.at(x0 + f * (x1 - x0), yb), speed_colour(f), 2)) << bin;
  }
  for (double f : {0.0, 0.5, 1.0}) {
    const int x = static_cast<int>(x0 + f * (x1 - x0));
    EXPECT_GT(inked(png, x - 14, x + 14, static_cast<int>(y0) + 30, view.height), 5) << "tick label at " << f;
  }
}

TEST(Figures, ScaleBarIsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(scale_bar_length(0.37), 0.2);
  EXPECT_DOUBLE_EQ(scale_bar_length(3.0), 2.0);
  EXPECT_DOUBLE_EQ(scale_bar_length(0.05), 0.05);
  EXPECT_DOUBLE_EQ(scale_bar_length(7.0), 5.0);
  EXPECT_DOUBLE_EQ(scale_bar_length(1.0), 1.0);
  EXPECT_DOUBLE_EQ(scale_bar_length(0.0), 0.0);
}

// The velocity panel shows |v − v_ground|: adding the same velocity to every disc (the ground
// supports included) changes neither the ground-relative speeds nor the scale.
TEST(Figures, VelocityIsRelativeToTheGround) {
  const fs::path dir = fs::temp_directory_path() / ("mdem_reports_ground_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  test::RunData still = test::wall_run(8, 5, 3, 5), moving = still;
  for (auto& v : moving.velocity)
    for (std::size_t i = 0; i < v.size(); i += 2) v[i] += 0.3, v[i + 1] -= 0.1;
  test::write_run((dir / "still.h5").string(), still);
  test::write_run((dir / "moving.h5").string(), moving);
  const RunFile a((dir / "still.h5").string()), b((dir / "moving.h5").string());
  const FrameData da = load_frame(a, 1), db = load_frame(b, 1);
  EXPECT_TRUE(db.has_ground);
  EXPECT_NEAR(db.ground_vx - da.ground_vx, 0.3, 1e-12);
  EXPECT_NEAR(db.ground_vz - da.ground_vz, -0.1, 1e-12);
  PanelScales sa, sb;
  widen_scales(sa, a, da);
  widen_scales(sb, b, db);
  ASSERT_GT(sa.speed_max, 0.01);  // the top sways at 2π·0.01 m/s at most
  EXPECT_NEAR(sb.speed_max, sa.speed_max, 1e-12);
  fs::remove_all(dir);
}

TEST(Figures, SpeedColourEnds) {
  EXPECT_TRUE(near(speed_colour(0), {68, 1, 84}, 0));
  EXPECT_TRUE(near(speed_colour(1), {253, 231, 37}, 0));
  EXPECT_TRUE(near(speed_colour(7), {253, 231, 37}, 0));
}

}  // namespace
}  // namespace mdem::reports
