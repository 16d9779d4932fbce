// RunFile reads what docs/output.md promises and names the file and dataset when it cannot.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mdem/input_error.hpp"
#include "reports/run_file.hpp"
#include "run_h5.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& path) {
  try {
    RunFile f(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFile, ReadsTheContract) {
  const fs::path dir = test::temp_dir("read");
  const std::string path = (dir / "run.h5").string();
  test::RunData data = test::wall_run();
  test::write_run(path, data);
  RunFile f(path);
  EXPECT_EQ(f.particle_count(), data.radius.size());
  EXPECT_EQ(f.bond_count(), data.bond_i.size());
  EXPECT_EQ(f.frame_count(), data.frame_time.size());
  EXPECT_EQ(f.division_names(), data.divisions);
  EXPECT_EQ(f.support_names(), data.supports);
  EXPECT_EQ(f.meta().scenario_name, "test run");
  EXPECT_EQ(f.meta().steps, 100000);
  EXPECT_DOUBLE_EQ(f.meta().thickness, 0.2);
  EXPECT_TRUE(f.meta().complete);
  EXPECT_EQ(f.frame_position(3), data.position[3]);
  EXPECT_EQ(f.frame_velocity(3), data.velocity[3]);
  EXPECT_EQ(f.frame_bond_state(10), data.bond_state[10]);
  EXPECT_EQ(f.frame_bond_normal_force(2), data.bond_force[2]);
  const FrameContacts c = f.frame_contacts(4);
  ASSERT_EQ(c.i.size(), 1u);
  EXPECT_DOUBLE_EQ(c.normal_force[0], data.contact_force[4]);
  EXPECT_TRUE(f.has_series("base_shear"));
  EXPECT_FALSE(f.has_series("lateral_strain"));
  EXPECT_EQ(f.series("base_shear"), data.series["base_shear"]);
  const std::vector<double> ct = f.series("cracks_tension");  // int64 on disk
  EXPECT_DOUBLE_EQ(ct.back(), static_cast<double>(data.int_series["cracks_tension"].back()));
  EXPECT_EQ(f.cracks().size(), data.crack_time.size());
  EXPECT_EQ(f.cracks().bond, data.crack_bond);
}

TEST(RunFile, MissingDatasetNamesFileAndDataset) {
  const fs::path dir = test::temp_dir("missing");
  for (const std::string name : {"/frames/bond_state", "/particles/radius", "/bonds/i", "/cracks/cause",
                                 "/divisions/name", "/frames/position"}) {
    test::RunData data = test::three_disc_run();
    data.omit.insert(name);
    const std::string path = (dir / "run.h5").string();
    test::write_run(path, data);
    const std::string msg = error_of(path);
    EXPECT_EQ(msg, path + ": missing dataset " + name);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(RunFile, NotHdf5AndNoSuchFile) {
  const fs::path dir = test::temp_dir("nothdf5");
  const std::string path = (dir / "x.h5").string();
  std::ofstream(path) << "this is not HDF5\n";
  EXPECT_EQ(error_of(path), path + ": not an HDF5 file");
  const std::string none = (dir / "absent.h5").string();
  EXPECT_EQ(error_of(none), none + ": cannot open: no such file");
}

TEST(RunFile, WrongShapeIsOneLine) {
  const fs::path dir = test::temp_dir("shape");
  test::RunData data = test::three_disc_run();
  data.division = {0, 0};  // [2] for 3 discs
  const std::string path = (dir / "run.h5").string();
  test::write_run(path, data);
  EXPECT_EQ(error_of(path), path + ": /particles/division has shape [2], expected [3]");
}

TEST(RunFile, FrameCountIsTheCompleteFrames) {
  // A writer stopped between appends: positions hold one frame more than /frames/time.
  const fs::path dir = test::temp_dir("partial");
  test::RunData data = test::three_disc_run();
  data.position.push_back(data.position.back());
  data.bond_state.push_back(data.bond_state.back());
  data.frame_time.pop_back();
  data.velocity.pop_back();
  data.bond_force.pop_back();
  const std::string path = (dir / "run.h5").string();
  test::write_run(path, data);
  RunFile f(path);
  EXPECT_EQ(f.frame_count(), 1u);
}

TEST(RunFile, OptionalDatasetsMayBeAbsent) {
  const fs::path dir = test::temp_dir("optional");
  test::RunData data = test::three_disc_run();
  data.omit = {"/particles/support", "/particles/mass", "/bonds/rest_length", "/meta"};
  data.velocity.clear();
  data.bond_force.clear();
  const std::string path = (dir / "run.h5").string();
  test::write_run(path, data);
  RunFile f(path);
  EXPECT_FALSE(f.has_frame_velocity());
  EXPECT_TRUE(f.frame_velocity(0).empty());
  EXPECT_EQ(f.support(), std::vector<int32_t>(3, 0));
  EXPECT_NEAR(f.bond_rest_length()[0], 0.1, 1e-15);
  EXPECT_FALSE(f.meta().has_complete);
  EXPECT_TRUE(f.series_time().empty());
  EXPECT_FALSE(f.has_series("base_shear"));
}

}  // namespace
}  // namespace mdem::reports

namespace {
// The tests write under /tmp/mdem_reports_<name>_<pid>; remove this process's directories at exit.
class RemoveTempDirs : public ::testing::Environment {
 public:
  void TearDown() override {
    namespace fs = std::filesystem;
    std::string suffix = std::to_string(::getpid());
    suffix.insert(suffix.begin(), '_');
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("mdem_reports_", 0) == 0 && name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        fs::remove_all(e.path(), ec);
    }
  }
};
const auto* const remove_temp_dirs = ::testing::AddGlobalTestEnvironment(new RemoveTempDirs);
}  // namespace
