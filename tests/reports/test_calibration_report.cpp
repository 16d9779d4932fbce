// The report of a calibration's curves file: one figure per virtual test, targets and
// measured values as in the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/calibration_report.hpp"
#include "run_h5.hpp"

namespace fs = std::filesystem;

TEST(CalibrationReport, CurvesFileGivesFiguresAndTargets) {
  const std::string curves = std::string(MDEM_SOURCE_DIR) + "/materials/c30.curves.h5";
  ASSERT_TRUE(mdem::reports::is_calibration_file(curves));
  const fs::path out = mdem::reports::test::temp_dir("calibration_report");  // name + pid, empty
  mdem::reports::generate_calibration_report(curves, out.string());
  for (const char* f : {"report.html", "summary.json", "figures/compression_stress_strain.png",
                        "figures/tension_stress_strain.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "summary.json");
  std::stringstream s;
  s << in.rdbuf();
  // C30's targets (materials/c30.mix.yaml): 30 MPa and 2.9 MPa.
  EXPECT_NE(s.str().find("\"compressive_strength\": 3e+07"), std::string::npos) << s.str();
  EXPECT_NE(s.str().find("\"tensile_strength\": 2900000"), std::string::npos) << s.str();
}

TEST(CalibrationReport, RunFileIsNotACalibrationFile) {
  EXPECT_FALSE(mdem::reports::is_calibration_file("/nonexistent.h5"));
  EXPECT_FALSE(mdem::reports::is_calibration_file(std::string(MDEM_SOURCE_DIR) + "/README.md"));
}
