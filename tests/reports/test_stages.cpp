// Stage selection: crack milestones and user times, deduplicated.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "reports/stages.hpp"
#include "run_h5.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

TEST(Stages, MilestonesAndEnd) {
  const fs::path dir = fs::temp_directory_path() / ("mdem_reports_stages_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const test::RunData data = test::wall_run(12, 8, 11, 40);
  test::write_run((dir / "run.h5").string(), data);
  RunFile run((dir / "run.h5").string());
  const std::vector<std::size_t> broken = broken_per_frame(run);
  ASSERT_EQ(broken.size(), 11u);
  // Independent count: cracks with time <= frame time.
  const double M = static_cast<double>(data.bond_i.size());
  for (std::size_t f = 0; f < 11; ++f) {
    std::size_t n = 0;
    for (double t : data.crack_time) n += t <= data.frame_time[f];
    EXPECT_EQ(broken[f], n);
  }
  const std::vector<Stage> s = choose_stages(run, {}, broken);
  ASSERT_FALSE(s.empty());
  // Frame 0 has no crack; frame 1 (t = 0.1) has ⌊0.1·41⌋ = 4 cracks ≥ 1 and ≥ ⌈1% of M⌉.
  EXPECT_EQ(s.front().frame, 1u);
  EXPECT_NE(s.front().label.find("first crack"), std::string::npos);
  EXPECT_EQ(s.back().frame, 10u);
  EXPECT_NE(s.back().label.find("end"), std::string::npos);
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_LT(s[k - 1].frame, s[k].frame);
  for (const Stage& st : s) EXPECT_EQ(st.broken, broken[st.frame]);
  // 20% is never reached with 40 cracks in M > 200 bonds: no such label.
  ASSERT_GT(M, 200);
  for (const Stage& st : s) EXPECT_EQ(st.label.find("20% broken"), std::string::npos);

  const std::vector<Stage> u = choose_stages(run, {0.52, 0.48, 2.0}, broken);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].frame, 5u);
  EXPECT_EQ(u[1].frame, 10u);
}

}  // namespace
}  // namespace mdem::reports
