// sweep.h5 and sweep.csv (reports/sweep_table.hpp): what write_sweep_table writes reads back
// unchanged, and a file that is not a sweep is refused by name.
#include "reports/sweep_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "h5/file.hpp"
#include "mdem/input_error.hpp"
#include "run_h5.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

SweepTable sample_table() {
  SweepTable t;
  t.scenario = "scenarios/sweeps/pier-ida.yaml";
  t.intensity_measure = "Sa(T1,5%)";
  t.im_unit = "g";
  t.period = 0.123456789;
  t.collapse_definition = "max drift > 10% or the collapse detector";
  SweepRow a;
  a.record = "elcentro";
  a.im = 0.1 + 0.2;  // not a short decimal: the CSV must still round-trip it
  a.level = 0.5;
  a.seed = 3;
  a.max_drift = 0.0123;
  a.residual_drift = 1e-5;
  a.damage_index = 0.25;
  a.peak_base_shear = 1.5e5;
  a.damage_state = "moderate";
  a.collapse = false;
  a.status = "finished";
  a.wall_time = 181.5;
  a.run = "runs/elcentro_l0.50_s3/run.h5";
  SweepRow b = a;
  b.record = "kobe, \"JMA\"";  // a comma and quotes: quoted in the CSV
  b.im = 1.2;
  b.level = 2.0;
  b.seed = 4;
  b.max_drift = 0.2;
  b.damage_state = "collapse";
  b.collapse = true;
  b.status = "unstable";
  b.run = "runs/kobe_l2.00_s4/run.h5";
  t.rows = {a, b};
  return t;
}

std::string error_of(const std::string& path) {
  try {
    read_sweep_table(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SweepTable, RoundTripsEveryColumnAndAttribute) {
  const fs::path dir = test::temp_dir("sweep_round");
  const SweepTable t = sample_table();
  write_sweep_table(dir.string(), t);
  for (const SweepTable& back : {read_sweep_table(dir.string()), read_sweep_table((dir / "sweep.h5").string())}) {
    EXPECT_EQ(back.scenario, t.scenario);
    EXPECT_EQ(back.intensity_measure, t.intensity_measure);
    EXPECT_EQ(back.im_unit, t.im_unit);
    EXPECT_EQ(back.period, t.period);
    EXPECT_EQ(back.collapse_definition, t.collapse_definition);
    ASSERT_EQ(back.rows.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const SweepRow& w = t.rows[k];
      const SweepRow& r = back.rows[k];
      EXPECT_EQ(r.record, w.record);
      EXPECT_EQ(r.im, w.im);  // float64 on disk: exact
      EXPECT_EQ(r.level, w.level);
      EXPECT_EQ(r.seed, w.seed);
      EXPECT_EQ(r.max_drift, w.max_drift);
      EXPECT_EQ(r.residual_drift, w.residual_drift);
      EXPECT_EQ(r.damage_index, w.damage_index);
      EXPECT_EQ(r.peak_base_shear, w.peak_base_shear);
      EXPECT_EQ(r.damage_state, w.damage_state);
      EXPECT_EQ(r.collapse, w.collapse);
      EXPECT_EQ(r.status, w.status);
      EXPECT_EQ(r.wall_time, w.wall_time);
      EXPECT_EQ(r.run, w.run);
    }
  }
  // Every dataset carries units and description; collapse is int64 0/1.
  h5::File f((dir / "sweep.h5").string(), h5::File::Mode::read);
  EXPECT_EQ(f.attr_string("/", "format"), std::string("mdem-sweep"));
  EXPECT_EQ(f.attr_int("/", "version"), int64_t{1});
  EXPECT_TRUE(f.attr_string("/", "created").has_value());
  const std::vector<std::string> members = f.members("/runs");
  EXPECT_EQ(members.size(), 13u);
  for (const std::string& m : members) {
    EXPECT_TRUE(f.attr_string("/runs/" + m, "units").has_value()) << m;
    EXPECT_FALSE(f.attr_string("/runs/" + m, "description").value_or("").empty()) << m;
  }
  EXPECT_EQ(f.read<int64_t>("/runs/collapse"), (std::vector<int64_t>{0, 1}));
  EXPECT_EQ(f.attr_string("/runs/peak_base_shear", "units"), std::string("N"));
}

TEST(SweepTable, CsvHasTheHeaderAndOneLinePerRun) {
  const fs::path dir = test::temp_dir("sweep_csv");
  write_sweep_table(dir.string(), sample_table());
  std::istringstream csv(read_text(dir / "sweep.csv"));
  std::string header, first, second, extra;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  EXPECT_EQ(header,
            "record,im,level,seed,max_drift,residual_drift,damage_index,peak_base_shear,damage_state,collapse,"
            "status,wall_time,run");
  EXPECT_EQ(first, "elcentro,0.30000000000000004,0.5,3,0.0123,1e-05,0.25,150000,moderate,0,finished,181.5,"
                   "runs/elcentro_l0.50_s3/run.h5");
  EXPECT_EQ(second.substr(0, 22), "\"kobe, \"\"JMA\"\"\",1.2,2,");
  EXPECT_FALSE(std::getline(csv, extra));
}

TEST(SweepTable, WritesUnderATemporaryNameAndRenames) {
  const fs::path dir = test::temp_dir("sweep_tmp");
  write_sweep_table(dir.string(), sample_table());
  // A second write replaces the first; no temporary is left behind.
  SweepTable t = sample_table();
  t.rows.pop_back();
  write_sweep_table(dir.string(), t);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"sweep.csv", "sweep.h5"}));
  EXPECT_EQ(read_sweep_table(dir.string()).rows.size(), 1u);
  // A stale temporary (a writer killed mid-file) is overwritten, not read.
  std::ofstream((dir / "sweep.h5.partial").string()) << "half a file";
  write_sweep_table(dir.string(), sample_table());
  EXPECT_FALSE(fs::exists(dir / "sweep.h5.partial"));
  EXPECT_EQ(read_sweep_table(dir.string()).rows.size(), 2u);
}

TEST(SweepTable, EmptyTableRoundTrips) {
  const fs::path dir = test::temp_dir("sweep_empty");
  SweepTable t = sample_table();
  t.rows.clear();
  write_sweep_table(dir.string(), t);
  EXPECT_TRUE(read_sweep_table(dir.string()).rows.empty());
}

TEST(SweepTable, RefusesMissingNonHdf5AndForeignFilesByName) {
  const fs::path dir = test::temp_dir("sweep_bad");
  const std::string missing = (dir / "sweep.h5").string();
  EXPECT_EQ(error_of(dir.string()), missing + ": cannot open: no such file");
  EXPECT_EQ(error_of(missing), missing + ": cannot open: no such file");

  const std::string text = (dir / "text.h5").string();
  std::ofstream(text) << "record,im\n";
  EXPECT_EQ(error_of(text), text + ": not an HDF5 file");

  const std::string foreign = (dir / "foreign.h5").string();
  {
    h5::File f(foreign, h5::File::Mode::create);
    f.write<double>("/x", {1.0});
  }
  EXPECT_EQ(error_of(foreign), foreign + ": not an mdem sweep (attribute format is absent, expected \"mdem-sweep\")");
}

TEST(SweepTable, RefusesColumnsOfUnequalLengthAndMissingColumns) {
  const fs::path dir = test::temp_dir("sweep_unequal");
  write_sweep_table(dir.string(), sample_table());
  const std::string path = (dir / "sweep.h5").string();
  {
    h5::File f(path, h5::File::Mode::write);
    f.remove("/runs/max_drift");
    f.write<double>("/runs/max_drift", {0.1, 0.2, 0.3});
  }
  EXPECT_EQ(error_of(path), path + ": /runs/max_drift has 3 rows, /runs/record has 2: columns of unequal length");
  {
    h5::File f(path, h5::File::Mode::write);
    f.remove("/runs/status");
  }
  EXPECT_EQ(error_of(dir.string()), path + ": /runs/max_drift has 3 rows, /runs/record has 2: columns of unequal length");
  write_sweep_table(dir.string(), sample_table());
  {
    h5::File f(path, h5::File::Mode::write);
    f.remove("/runs/status");
  }
  EXPECT_EQ(error_of(path), path + ": missing dataset /runs/status");
}

}  // namespace
}  // namespace mdem::reports
