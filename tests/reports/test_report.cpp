// generate_report end to end: page, links, PDF, comparison, animation with and without ffmpeg, errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "mdem/input_error.hpp"
#include "reports/report.hpp"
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

// PATH set for one test and restored after (the animation looks for ffmpeg there).
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& p) : old_(std::getenv("PATH") ? std::getenv("PATH") : "") { setenv("PATH", p.c_str(), 1); }
  ~ScopedPath() { setenv("PATH", old_.c_str(), 1); }

 private:
  std::string old_;
};

TEST(Report, EveryReferencedFileExists) {
  const fs::path dir = test::temp_dir("report");
  test::write_run((dir / "run.h5").string(), test::wall_run());
  const fs::path out = dir / "report";
  ScopedPath path((dir / "nothing_here").string());  // no ffmpeg: animation skipped with a note
  generate_report({(dir / "run.h5").string()}, out.string(), {});
  expect_references_exist(out);
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("test run"), std::string::npos);
  EXPECT_NE(html.find("ffmpeg is not on PATH"), std::string::npos);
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

TEST(Report, AnimationWithFfmpegOnPath) {
  const fs::path dir = test::temp_dir("anim");
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  // A stand-in ffmpeg: checks the frames exist and writes its last argument.
  {
    std::ofstream s(bin / "ffmpeg");
    s << "#!/bin/sh\nfor a; do last=\"$a\"; done\n"
         "ls \"$(dirname \"$last\")\"/anim_frames/frame_0000.png >/dev/null || exit 3\n"
         "printf GIF89a > \"$last\"\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  test::write_run((dir / "run.h5").string(), test::wall_run(8, 5, 4, 10));
  const fs::path out = dir / "report";
  ReportOptions opt;
  opt.pdf = false;
  {
    ScopedPath path(bin.string() + ":/usr/bin:/bin");
    generate_report({(dir / "run.h5").string()}, out.string(), opt);
  }
  EXPECT_TRUE(fs::exists(out / "figures" / "cracks.gif"));
  EXPECT_FALSE(fs::exists(out / "figures" / "anim_frames"));
  EXPECT_NE(slurp(out / "report.html").find("src=\"figures/cracks.gif\""), std::string::npos);
  expect_references_exist(out);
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
