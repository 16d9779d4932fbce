// `mdem report DIR/` on a sweep folder (issue 18): the page goes into the folder, -o elsewhere,
// and a folder with neither sweep.h5 nor run.h5 is a located error with exit status 2.
#include <gtest/gtest.h>

#include <filesystem>

#include "../reports/sweep_h5.hpp"
#include "reports/sweep_table.hpp"
#include "scratch_dir.hpp"

namespace mdem {
namespace {

namespace fs = std::filesystem;

TEST(SweepReportCli, WritesReportHtmlIntoTheSweepFolder) {
  test::ScratchDir dir;
  const fs::path sweep = dir / "ida";
  reports::write_sweep_table(sweep.string(), reports::test::synthetic_sweep(3));
  test::CliRun r = test::run_cli(dir, "report " + sweep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + (sweep / "report.html").string() + "\n");
  EXPECT_NE(test::read_text(sweep / "report.html").find("<h2>Fragility</h2>"), std::string::npos);
  EXPECT_TRUE(fs::exists(sweep / "sweep_summary.json"));
  EXPECT_TRUE(fs::exists(sweep / "figures" / "fragility_collapse.png"));
  // Again: the sweep's own report is replaced (it is derived from sweep.h5).
  r = test::run_cli(dir, "report " + sweep.string() + "/");
  EXPECT_EQ(r.status, 0) << r.err;
  // sweep.h5 itself, with -o elsewhere.
  r = test::run_cli(dir, "report " + (sweep / "sweep.h5").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = test::read_text(dir / "out" / "report.html");
  EXPECT_NE(html.find("href=\"../ida/runs/rec01_l0.10_s1/run.h5\""), std::string::npos);
  // An earlier report at -o is kept without --force, as for runs.
  r = test::run_cli(dir, "report " + sweep.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
}

TEST(SweepReportCli, FolderWithoutSweepOrRunIsALocatedError) {
  test::ScratchDir dir;
  fs::create_directories(dir / "empty");
  const test::CliRun r = test::run_cli(dir, "report " + (dir / "empty").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, (dir / "empty").string() +
                       ": holds neither sweep.h5 (mdem sweep) nor run.h5 (mdem run); give a run.h5 file or a sweep "
                       "folder\n");
  EXPECT_FALSE(fs::exists(dir / "empty" / "report.html"));
}

}  // namespace
}  // namespace mdem
