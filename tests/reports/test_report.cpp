// generate_report end to end: page, links, PDF, comparison, animation, damage basis, supports, errors.
#include <gif_lib.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "mdem/input_error.hpp"
#include "reports/figures.hpp"
#include "reports/report.hpp"
#include "reports/run_file.hpp"
#include "run_h5.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> references(const std::string& html) {
  std::vector<std::string> out;
  const std::regex attr(R"((?:src|href)\s*=\s*"([^"]*)\")");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

void expect_references_exist(const fs::path& outdir) {
  const std::string html = slurp(outdir / "report.html");
  const std::vector<std::string> refs = references(html);
  EXPECT_GT(refs.size(), 10u);
  for (const std::string& r : refs) {
    EXPECT_EQ(r.find("://"), std::string::npos) << r << " is not a relative file (the page must open offline)";
    EXPECT_NE(r.front(), '/') << r;
    EXPECT_TRUE(fs::exists(outdir / r)) << r;
    EXPECT_GT(fs::file_size(outdir / r), 0u) << r;
  }
}

TEST(Report, EveryReferencedFileExists) {
  const fs::path dir = test::temp_dir("report");
  test::write_run((dir / "run.h5").string(), test::wall_run());
  const fs::path out = dir / "report";
  generate_report({(dir / "run.h5").string()}, out.string(), {});
  expect_references_exist(out);
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("test run"), std::string::npos);
  EXPECT_NE(html.find("src=\"figures/cracks.gif\""), std::string::npos);
  EXPECT_NE(html.find("c30.material.yaml"), std::string::npos);  // material block shown
  EXPECT_NE(html.find("stress–strain"), std::string::npos);       // skipped with a note: platen force all zero
  EXPECT_NE(html.find("/series/platen_force is all zero"), std::string::npos);
  for (const char* f : {"figures/ground_acceleration.png", "figures/spectrum.svg", "figures/hysteresis.png",
                        "figures/stage1_springs.svg", "figures/cracks.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(slurp(out / "report.pdf").substr(0, 5), "%PDF-");
  EXPECT_FALSE(fs::exists(out / "report.html.partial"));
}

TEST(Report, ComparisonHasAColumnPerRun) {
  const fs::path dir = test::temp_dir("compare");
  test::RunData a = test::wall_run(), b = test::wall_run(10, 6, 5, 60);
  b.meta_strings["scenario_name"] = "other <run>";
  test::write_run((dir / "a.h5").string(), a);
  test::write_run((dir / "b.h5").string(), b);
  const fs::path out = dir / "report";
  ReportOptions opt;
  opt.animation = false;
  generate_report({(dir / "a.h5").string(), (dir / "b.h5").string()}, out.string(), opt);
  expect_references_exist(out);
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("other &lt;run&gt;"), std::string::npos);
  EXPECT_NE(html.find("run1_stage1_springs.png"), std::string::npos);
  EXPECT_NE(html.find("run2_stage1_springs.png"), std::string::npos);
}

// The GIF is written in-process: one image per frame (up to 200) at the stage view's size,
// read back with giflib's decoder.
TEST(Report, AnimationIsAGifWithOneImagePerFrame) {
  const fs::path dir = test::temp_dir("anim");
  test::write_run((dir / "run.h5").string(), test::wall_run(8, 5, 4, 10));
  const fs::path out = dir / "report";
  ReportOptions opt;
  opt.pdf = false;
  generate_report({(dir / "run.h5").string()}, out.string(), opt);
  const fs::path gif_path = out / "figures" / "cracks.gif";
  ASSERT_TRUE(fs::exists(gif_path));
  EXPECT_FALSE(fs::exists(out / "figures" / "cracks.gif.partial"));
  EXPECT_NE(slurp(out / "report.html").find("src=\"figures/cracks.gif\""), std::string::npos);
  int err = 0;
  GifFileType* gif = DGifOpenFileName(gif_path.c_str(), &err);
  ASSERT_NE(gif, nullptr) << GifErrorString(err);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
  EXPECT_EQ(gif->ImageCount, 4);  // 4 frames in the run
  const RunFile run((dir / "run.h5").string());
  const View v = make_view(run);
  EXPECT_EQ(gif->SWidth, v.width);
  EXPECT_EQ(gif->SHeight, v.height);
  // The last frame has cracks: some pixel of it is the tension colour, exactly (it is in the palette).
  const SavedImage& last = gif->SavedImages[gif->ImageCount - 1];
  const ColorMapObject* map = gif->SColorMap;
  bool red = false;
  for (int k = 0; k < last.ImageDesc.Width * last.ImageDesc.Height && !red; ++k) {
    const GifColorType c = map->Colors[last.RasterBits[k]];
    red = c.Red == tension_colour.r && c.Green == tension_colour.g && c.Blue == tension_colour.b;
  }
  EXPECT_TRUE(red);
  DGifCloseFile(gif, &err);
  expect_references_exist(out);
}

// The text between `from` and the next `to` after it.
std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t a = text.find(from);
  if (a == std::string::npos) return {};
  const std::size_t b = text.find(to, a + from.size());
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// The page says where each damage-state bound comes from, keeps the support ("footing", all
// discs ground supports) out of the members' table, and draws the base shear's low-pass curve.
TEST(Report, DamageBasisSupportsApartAndFilteredBaseShear) {
  const fs::path dir = test::temp_dir("basis");
  test::write_run((dir / "run.h5").string(), test::wall_run());
  const fs::path out = dir / "report";
  ReportOptions opt;
  opt.animation = false;
  generate_report({(dir / "run.h5").string()}, out.string(), opt);
  const std::string html = slurp(out / "report.html");
  const std::string thresholds = between(html, "<table class=\"thresholds\">", "</table>");
  ASSERT_FALSE(thresholds.empty());
  EXPECT_NE(thresholds.find("FEMA 356 Table C1-3, concrete walls, Immediate Occupancy"), std::string::npos);
  EXPECT_NE(thresholds.find("Collapse Prevention"), std::string::npos);
  EXPECT_NE(thresholds.find("damage index: mdem&#39;s own bound"), std::string::npos);

  const std::string members = between(html, "<h3>per member (division)</h3>", "</table>");
  ASSERT_FALSE(members.empty());
  EXPECT_NE(members.find(">wall<"), std::string::npos);
  EXPECT_NE(members.find(">column<"), std::string::npos);
  EXPECT_EQ(members.find("footing"), std::string::npos);
  const std::string supports = between(html, "Supports, not members", "</p>");
  EXPECT_NE(supports.find("footing"), std::string::npos);

  // Peak top displacement: the fixture's top moves 0.01·sin(2πt) + 0.002·t; its peak of |·| is
  // written with 3 digits in mm.
  EXPECT_NE(html.find("peak top displacement (relative to the ground)"), std::string::npos);
  EXPECT_NE(html.find("relative to the ground</b>"), std::string::npos);

  const std::string shear = between(html, "<h3>base shear</h3>", "<h3>");
  EXPECT_NE(shear.find("low-pass"), std::string::npos);
  EXPECT_NE(shear.find("cut-off (−3 dB) 5 Hz"), std::string::npos);
  EXPECT_NE(between(html, "<h3>hysteresis", "<h3>").find("coloured by time"), std::string::npos);
  EXPECT_NE(between(html, "<h3>elastic response spectrum", "<h3>").find("T1 is not marked"), std::string::npos);
}

TEST(Report, UserStageTimes) {
  const fs::path dir = test::temp_dir("user_stages");
  test::write_run((dir / "run.h5").string(), test::wall_run(8, 5, 11, 10));
  const fs::path out = dir / "report";
  ReportOptions opt;
  opt.pdf = false;
  opt.animation = false;
  opt.stage_times = {0.21, 0.19, 0.88};  // frames at 0.0, 0.1, ..., 1.0 → frames 2 and 9
  generate_report({(dir / "run.h5").string()}, out.string(), opt);
  EXPECT_TRUE(fs::exists(out / "figures" / "stage2_particles.png"));
  EXPECT_FALSE(fs::exists(out / "figures" / "stage3_particles.png"));
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("t = 0.21 s, t = 0.19 s"), std::string::npos);
}

TEST(Report, LabTestHasStressStrain) {
  const fs::path dir = test::temp_dir("lab");
  test::RunData r = test::wall_run(8, 6, 3, 10);
  for (std::size_t k = 0; k < r.series_time.size(); ++k) {
    r.series["platen_displacement"][k] = 1e-4 * r.series_time[k];
    r.series["platen_force"][k] = 1e5 * r.series_time[k];
  }
  test::write_run((dir / "run.h5").string(), r);
  const fs::path out = dir / "report";
  ReportOptions opt;
  opt.pdf = false;
  opt.animation = false;
  generate_report({(dir / "run.h5").string()}, out.string(), opt);
  EXPECT_TRUE(fs::exists(out / "figures" / "stress_strain.png"));
}

TEST(Report, BadInputIsOneLineNamingFileAndDataset) {
  const fs::path dir = test::temp_dir("bad");
  test::RunData r = test::three_disc_run();
  r.omit = {"/frames/bond_state"};
  const std::string bad = (dir / "run.h5").string();
  test::write_run(bad, r);
  const std::string good = (dir / "good.h5").string();
  test::write_run(good, test::three_disc_run());
  const fs::path out = dir / "report";
  try {
    generate_report({good, bad}, out.string(), {});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), (bad + ": missing dataset /frames/bond_state").c_str());
  }
  EXPECT_FALSE(fs::exists(out));  // nothing written before every input was checked

  const std::string text = (dir / "x.h5").string();
  std::ofstream(text) << "key: value\n";
  try {
    generate_report({text}, out.string(), {});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), (text + ": not an HDF5 file").c_str());
  }
}

TEST(Report, ThreeDiscRunWithoutSeriesSkipsPlotsWithNotes) {
  const fs::path dir = test::temp_dir("noseries");
  test::write_run((dir / "run.h5").string(), test::three_disc_run());
  const fs::path out = dir / "report";
  ReportOptions opt;
  opt.animation = false;
  generate_report({(dir / "run.h5").string()}, out.string(), opt);
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("skipped: /series/base_shear is not in the run file"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "figures" / "cracks.png"));  // from /cracks when the series is absent
  expect_references_exist(out);
}

}  // namespace
}  // namespace mdem::reports
