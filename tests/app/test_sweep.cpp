// `mdem sweep` (docs/sweep.md; issue 18): a serial sweep's rows and intensities, the same run
// files under mpirun, a killed child retried, a rerun that skips what is done, located errors
// in sweep.yaml. The structure is a 75-disc block on the ground, 0.25 s of each record: about
// 0.4 s a run.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/sweep_file.hpp"
#include "h5/file.hpp"
#include "mdem/constants.hpp"
#include "reports/sweep_table.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
using mdem::test::ScratchDir;
using mdem::test::read_text;
using mdem::test::run_cli;

namespace {

const std::string kData = std::string(MDEM_SOURCE_DIR) + "/records/data/";

// A block of soft, weakly bonded discs on shaking ground (dt ≈ 2e-5 s: 12 700 steps to 0.25 s).
void write_block(const ScratchDir& dir) {
  std::ofstream(dir / "block.yaml")
      << "name: sweep test block\n"
         "seed: 1\n"
         "structure: {template: block, nx: 5, nz: 14, diameter: 50 mm, thickness: 0.1 m, support: ground}\n"
         "materials:\n"
         "  block: {density: 2400 kg/m3, kn_pore: 2e7 N/m, ks_pore: 0.8e7 N/m, kn_contact: 2e7 N/m,\n"
         "          ks_contact: 0.8e7 N/m, alpha: 1.05, beta: 1.002, cohesion: 300 N, pore_friction: 0.5,\n"
         "          contact_friction: 0.5, dashpot_ratio: 0.05}\n"
         "load:\n"
         "  gravity: on\n"
         "  ground_motion: {apply: support, kind: record, file: " + kData + "ElCentro1940_IELC180.AT2, scale: 2}\n"
         "duration: 2 s\n"
         "output: {frames_every: 0.05 s, series_every: 1 ms}\n";
}

// The three bundled records (two AT2 files and a text file that needs its unit) at `levels`.
std::string write_sweep(const ScratchDir& dir, const std::string& levels, const std::string& extra = "",
                        const std::string& name = "sweep.yaml") {
  write_block(dir);
  std::ofstream(dir / name) << "scenario: block.yaml\n"
                               "records:\n"
                               "  - " + kData + "ElCentro1940_IELC180.AT2\n"
                               "  - " + kData + "LOMAP-A02043.at2\n"
                               "  - {file: " + kData + "Northridge.dat, unit: g}\n"
                               "intensity: {measure: PGA, levels: [" + levels + "]}\n"
                               "seeds: [1]\n"
                               "duration: 0.25 s\n"
                               "collapse: {drift: 10 %}\n" + extra;
  return (dir / name).string();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

std::vector<std::string> run_h5_files(const fs::path& sweep_dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(sweep_dir / "runs")) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string mpirun() {
  for (const char* dir : {"/usr/bin/", "/usr/local/bin/"})
    if (::access((std::string(dir) + "mpirun").c_str(), X_OK) == 0) return std::string(dir) + "mpirun";
  return "";
}

}  // namespace

// 3 records x 3 levels: 9 runs, 9 rows in the same order in sweep.csv and sweep.h5 (record,
// then level), each with the IM of its scaled record equal to its level, and each run's folder
// self-explanatory (its scenario copy says the scaling; summary.json is there).
TEST(Sweep, SerialSweepOfThreeRecordsAtThreeLevels) {
  const ScratchDir dir;
  const std::string sweep = write_sweep(dir, "0.2 g, 0.5 g, 1 g");
  const auto r = run_cli(dir, "sweep " + sweep + " -o " + (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const mdem::reports::SweepTable t = mdem::reports::read_sweep_table((dir / "out").string());
  EXPECT_EQ(t.intensity_measure, "PGA");
  ASSERT_EQ(t.rows.size(), 9u);
  const std::vector<std::string> records = {"ElCentro1940_IELC180", "LOMAP-A02043", "Northridge"};
  const std::vector<double> levels = {0.2, 0.5, 1.0};
  const auto csv = lines_of(read_text(dir / "out/sweep.csv"));
  ASSERT_EQ(csv.size(), 10u);
  for (std::size_t k = 0; k < 9; ++k) {
    const auto& row = t.rows[k];
    EXPECT_EQ(row.record, records[k / 3]);
    EXPECT_DOUBLE_EQ(row.level, levels[k % 3]);
    EXPECT_EQ(row.status, "finished");
    // The IM is measured from the record as the run reads and scales it; scaling to a PGA is
    // exact up to rounding, 1% is the tolerance.
    EXPECT_NEAR(row.im / row.level, 1.0, 0.01) << row.record;
    EXPECT_EQ(csv[k + 1].rfind(row.record + ",", 0), 0u) << csv[k + 1];
    EXPECT_NE(csv[k + 1].find("," + row.run), std::string::npos) << csv[k + 1];
    const fs::path run_dir = dir / "out" / fs::path(row.run).parent_path();
    EXPECT_TRUE(fs::exists(run_dir / "summary.json")) << run_dir;
    EXPECT_TRUE(fs::exists(run_dir / "run.log")) << run_dir;
    EXPECT_NE(read_text(run_dir / "scenario.yaml").find("scale_to_pga: "), std::string::npos);
    EXPECT_GT(row.peak_base_shear, 0.0);
  }
  // The scaling reached the runs: the ground acceleration a run applied is its record's times
  // its level, so the runs of one record at 1 g and 0.2 g differ by 5 exactly (the support
  // motion's baseline correction is linear too). 1e-9 allows for rounding of the factors.
  for (std::size_t rec = 0; rec < 3; ++rec) {
    const auto peak = [&](std::size_t row) {
      const mdem::h5::File f((dir / "out" / t.rows[row].run).string(), mdem::h5::File::Mode::read);
      double p = 0.0;
      for (double a : f.read<double>("/series/ground_acceleration")) p = std::max(p, std::abs(a));
      return p;
    };
    const double low = peak(3 * rec), high = peak(3 * rec + 2);
    ASSERT_GT(low, 0.0);
    EXPECT_NEAR(high / low, 5.0, 5e-9) << records[rec];
    EXPECT_LE(high, 1.0 * mdem::standard_gravity * (1 + 1e-9)) << records[rec];
  }
}

// Under mpirun -n 3 the ranks share the 9 runs from rank 0's queue; each run.h5 is byte for byte
// the serial sweep's (SOURCE_DATE_EPOCH for /meta created; both sweeps write to the same folder,
// since a run keeps the path of its scenario copy).
TEST(Sweep, MpiRunFilesAreByteIdenticalToTheSerialSweep) {
  const std::string launcher = mpirun();
  if (launcher.empty()) GTEST_SKIP() << "mpirun is not installed (Debian: openmpi-bin, libopenmpi-dev; make deps)";
  const ScratchDir dir;
  const std::string sweep = write_sweep(dir, "0.2 g, 0.5 g, 1 g");
  const std::string out = (dir / "out").string();
  const std::string env = "SOURCE_DATE_EPOCH=1700000000";
  const auto serial = run_cli(dir, "sweep " + sweep + " -o " + out + " --jobs 1", env);
  ASSERT_EQ(serial.status, 0) << serial.out << serial.err;
  fs::rename(dir / "out", dir / "serial");
  const std::string root = ::geteuid() == 0 ? " --allow-run-as-root" : "";
  const std::string cmd = env + " " + launcher + " -n 3 --oversubscribe" + root + " " + MDEM_BINARY + " sweep " +
                          sweep + " -o " + out + " > " + (dir / "mpi_out.txt").string() + " 2> " +
                          (dir / "mpi_err.txt").string();
  const int status = std::system(cmd.c_str());
  ASSERT_EQ(status, 0) << read_text(dir / "mpi_out.txt") << read_text(dir / "mpi_err.txt");
  EXPECT_NE(read_text(dir / "mpi_out.txt").find("3 MPI ranks"), std::string::npos) << read_text(dir / "mpi_out.txt");
  const auto runs = run_h5_files(dir / "serial");
  ASSERT_EQ(runs.size(), 9u);
  EXPECT_EQ(run_h5_files(dir / "out"), runs);
  for (const std::string& run : runs) {
    const std::string a = read_text(dir / "serial/runs" / run / "run.h5");
    const std::string b = read_text(dir / "out/runs" / run / "run.h5");
    ASSERT_GT(a.size(), 1000u) << run;
    EXPECT_TRUE(a == b) << run << ": run.h5 differs between the serial and the MPI sweep";
  }
  // The tables agree too, but for the wall times.
  const auto ts = mdem::reports::read_sweep_table((dir / "serial").string());
  const auto tm = mdem::reports::read_sweep_table(out);
  ASSERT_EQ(ts.rows.size(), tm.rows.size());
  for (std::size_t k = 0; k < ts.rows.size(); ++k) {
    EXPECT_EQ(ts.rows[k].run, tm.rows[k].run);
    EXPECT_EQ(ts.rows[k].max_drift, tm.rows[k].max_drift);
  }
}

// A child killed (SIGKILL, the test hook) after its first checkpoint is a failed attempt, not a
// dead sweep: the run is retried from its checkpoint, its row says finished, the log says so.
TEST(Sweep, KilledChildIsRetriedFromItsCheckpoint) {
  const ScratchDir dir;
  const std::string sweep = write_sweep(dir, "0.5 g", "checkpoint_every: 500\n");
  const std::string victim = "LOMAP-A02043_l0.5_s1";
  const auto r = run_cli(dir, "sweep " + sweep + " -o " + (dir / "out").string() + " --jobs 2",
                         "MDEM_SWEEP_TEST_KILL=" + victim);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("run " + victim + " died by signal 9"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("retrying it from its checkpoint"), std::string::npos) << r.err;
  EXPECT_NE(read_text(dir / "out/sweep.log").find("run " + victim + " died by signal 9"), std::string::npos);
  EXPECT_NE(r.out.find("1 retried"), std::string::npos) << r.out;
  const auto t = mdem::reports::read_sweep_table((dir / "out").string());
  ASSERT_EQ(t.rows.size(), 3u);
  for (const auto& row : t.rows) EXPECT_EQ(row.status, "finished") << row.record;
  // The second attempt continued from the checkpoint (not from the start), and finished the run.
  const std::string console = read_text(dir / "out/runs" / victim / "console.txt");
  EXPECT_NE(console.find("resuming from"), std::string::npos) << console;
  EXPECT_NE(console.find("finished after 12715 steps"), std::string::npos) << console;
}

// SIGTERM to the sweep (a `kill`, a scheduler's cancel): it passes SIGTERM on to its running
// children, which keep a checkpoint and exit 3, and it exits 3 itself with no child left
// behind; the same command again resumes the interrupted runs and completes the sweep.
TEST(Sweep, SigtermStopsTheRunsUnderWayAndARerunResumesThem) {
  const ScratchDir dir;
  write_block(dir);
  std::ofstream(dir / "sweep.yaml") << "scenario: block.yaml\n"
                                       "records:\n"
                                       "  - " + kData + "ElCentro1940_IELC180.AT2\n"
                                       "  - " + kData + "LOMAP-A02043.at2\n"
                                       "  - {file: " + kData + "Northridge.dat, unit: g}\n"
                                       "intensity: {measure: PGA, levels: [0.3 g]}\n"
                                       "duration: 2 s\n"
                                       "checkpoint_every: 1000\n";
  const fs::path out = dir / "out";
  const std::string cmd = std::string(MDEM_BINARY) + " sweep " + (dir / "sweep.yaml").string() + " -o " + out.string() + " --jobs 2";
  // The sweep in the background; its pid and, once it ends, its exit status in files.
  const std::string bg = "sh -c '" + cmd + " >" + (dir / "o.txt").string() + " 2>" + (dir / "e.txt").string() +
                         " & echo $! >" + (dir / "pid").string() + "; wait $!; echo $? >" + (dir / "status").string() + "' &";
  ASSERT_EQ(std::system(bg.c_str()), 0);
  // Signal it once a run has written its first checkpoint (the runs are then under way).
  auto has_checkpoint = [&] {
    std::error_code ec;
    if (!fs::exists(out / "runs", ec)) return false;
    for (const auto& e : fs::directory_iterator(out / "runs", ec))
      if (fs::exists(e.path() / "run.h5.checkpoint", ec)) return true;
    return false;
  };
  for (int k = 0; k < 600 && !has_checkpoint(); ++k) ::usleep(50000);
  ASSERT_TRUE(has_checkpoint()) << read_text(dir / "e.txt");
  const std::string pid = lines_of(read_text(dir / "pid")).at(0);
  ASSERT_EQ(std::system(("kill -TERM " + pid).c_str()), 0);
  for (int k = 0; k < 600 && !fs::exists(dir / "status"); ++k) ::usleep(50000);
  ASSERT_TRUE(fs::exists(dir / "status"));
  EXPECT_EQ(lines_of(read_text(dir / "status")).at(0), "3") << read_text(dir / "e.txt");
  const std::string err = read_text(dir / "e.txt");
  EXPECT_NE(err.find("run(s) interrupted, their checkpoints kept"), std::string::npos) << err;
  // No child outlived the sweep (the pattern's [ ] keeps pgrep from matching its own shell).
  EXPECT_NE(std::system(("pgrep -f '[ ]" + (out / "runs").string() + "' >/dev/null").c_str()), 0);
  // The same command completes the sweep, resuming at least one interrupted run.
  const auto again = run_cli(dir, "sweep " + (dir / "sweep.yaml").string() + " -o " + out.string() + " --jobs 2");
  ASSERT_EQ(again.status, 0) << again.out << again.err;
  const auto t = mdem::reports::read_sweep_table(out.string());
  ASSERT_EQ(t.rows.size(), 3u);
  int resumed = 0;
  for (const auto& row : t.rows) {
    EXPECT_EQ(row.status, "finished") << row.record;
    resumed += read_text((out / row.run).parent_path() / "console.txt").find("resuming from") != std::string::npos;
  }
  EXPECT_GE(resumed, 1);
}

// Run again, the same command skips the finished runs (their run.h5 is untouched) and keeps
// their rows; a run whose folder was removed is run again.
TEST(Sweep, RerunSkipsFinishedRuns) {
  const ScratchDir dir;
  const std::string sweep = write_sweep(dir, "0.3 g");
  const std::string cmd = "sweep " + sweep + " -o " + (dir / "out").string() + " --jobs 2";
  ASSERT_EQ(run_cli(dir, cmd).status, 0);
  const auto before = mdem::reports::read_sweep_table((dir / "out").string());
  ASSERT_EQ(before.rows.size(), 3u);
  struct stat kept {};
  ASSERT_EQ(::stat((dir / "out" / before.rows[0].run).c_str(), &kept), 0);
  fs::remove_all(dir / "out/runs/Northridge_l0.3_s1");
  const auto again = run_cli(dir, cmd);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("2 finished earlier (kept), 1 to run"), std::string::npos) << again.out;
  struct stat now {};
  ASSERT_EQ(::stat((dir / "out" / before.rows[0].run).c_str(), &now), 0);
  EXPECT_EQ(now.st_ino, kept.st_ino);
  EXPECT_EQ(now.st_mtim.tv_sec, kept.st_mtim.tv_sec);
  EXPECT_EQ(now.st_mtim.tv_nsec, kept.st_mtim.tv_nsec);
  const auto after = mdem::reports::read_sweep_table((dir / "out").string());
  ASSERT_EQ(after.rows.size(), 3u);
  EXPECT_EQ(after.rows[0].wall_time, before.rows[0].wall_time);  // the kept row, as it was
  EXPECT_EQ(after.rows[2].status, "finished");
  // Another sweep file into the same folder is refused; --force starts over.
  const std::string other = write_sweep(dir, "0.4 g", "", "other.yaml");
  const auto refused = run_cli(dir, "sweep " + other + " -o " + (dir / "out").string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("holds another sweep"), std::string::npos) << refused.err;
}

// Bad sweep files: exit 2, one line, file:line:column and the key.
TEST(Sweep, BadSweepFileIsALocatedError) {
  const ScratchDir dir;
  write_block(dir);
  const std::map<std::string, std::string> cases = {
      {"scenario: block.yaml\nrecords: [" + kData + "LOMAP-A02043.at2]\nintensity: {measure: PGV, levels: [0.1 g]}\n",
       "sweep.yaml:3:22: intensity.measure: expected one of PGA, Sa, got \"PGV\""},
      {"scenario: block.yaml\nrecords: [" + kData + "LOMAP-A02043.at2]\nintensity: {measure: PGA, levels: [0.1 g, -2 g]}\n",
       "sweep.yaml:3:43: intensity.levels[1]: expected a positive acceleration up to 10 g, got \"-2 g\""},
      {"scenario: block.yaml\nrecords: [" + kData + "LOMAP-A02043.at2]\nintensity: {measure: Sa, levels: [0.1 g]}\n",
       "sweep.yaml:3:12: intensity: missing required key `period`"},
      {"scenario: block.yaml\nrecords: [nowhere.at2]\nintensity: {measure: PGA, levels: [0.1 g]}\n",
       "sweep.yaml:2:11: records[0]: record file not found"},
      {"scenario: block.yaml\nrecords:\n  - {file: " + kData + "Northridge.dat}\nintensity: {measure: PGA, levels: [0.1 g]}\n",
       "sweep.yaml:3:5: records[0]: Northridge, read as the scenario's load.ground_motion: missing required key `unit`"},
      {"scenario: block.yaml\nrecords: [" + kData + "LOMAP-A02043.at2]\nintensity: {measure: PGA, levels: [0.1 g]}\nseeds: [1, 1]\n",
       "sweep.yaml:4:12: seeds[1]: expected each seed once"},
      {"scenario: block.yaml\nrecords: [" + kData + "LOMAP-A02043.at2]\nintensity: {measure: PGA, levels: [0.1 g]}\ncolapse: {drift: 5 %}\n",
       "sweep.yaml:4:1: unknown key `colapse`; did you mean `collapse`?"},
  };
  for (const auto& [text, expected] : cases) {
    std::ofstream(dir / "sweep.yaml") << text;
    const auto r = run_cli(dir, "sweep " + (dir / "sweep.yaml").string() + " -o " + (dir / "out").string());
    EXPECT_EQ(r.status, 2) << text;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << "a refused sweep wrote nothing";
  }
}

// Sa(T1, 5%): each record is scaled by the factor that brings its spectral acceleration at T1 to
// the level; the row's IM is measured again on the scaled record.
TEST(Sweep, SpectralAccelerationLevels) {
  const ScratchDir dir;
  write_block(dir);
  std::ofstream(dir / "sweep.yaml") << "scenario: block.yaml\n"
                                       "records: [" + kData + "ElCentro1940_IELC180.AT2, " + kData + "LOMAP-A02043.at2]\n"
                                       "intensity: {measure: Sa, period: 0.5 s, levels: [0.3 g, 0.6 g]}\n"
                                       "duration: 0.05 s\n";
  const auto r = run_cli(dir, "sweep " + (dir / "sweep.yaml").string() + " -o " + (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = mdem::reports::read_sweep_table((dir / "out").string());
  EXPECT_EQ(t.intensity_measure, "Sa(T1,5%)");
  EXPECT_DOUBLE_EQ(t.period, 0.5);
  ASSERT_EQ(t.rows.size(), 4u);
  for (const auto& row : t.rows) EXPECT_NEAR(row.im / row.level, 1.0, 0.01) << row.run;
  EXPECT_NE(read_text(dir / "out/runs/LOMAP-A02043_l0.6_s1/scenario.yaml").find("scale: "), std::string::npos);
}

// `period: measured`: T1 is the free-vibration period of the structure after a small ground
// pulse, here checked against the peak of the top displacement's Fourier amplitude (another
// method on the same series: a single-mode decay peaks within a fraction of the 1/0.9 s ≈ 1.1 Hz
// resolution, searched on a 0.05 Hz grid; 3% at the block's ~38 Hz). The rows' Sa is then taken
// at that T1, and a rerun reads the kept measurement instead of running it again.
TEST(Sweep, MeasuredPeriodIsTheFreeVibrationPeriod) {
  const ScratchDir dir;
  write_block(dir);
  std::ofstream(dir / "sweep.yaml") << "scenario: block.yaml\n"
                                       "records: [" + kData + "ElCentro1940_IELC180.AT2]\n"
                                       "intensity: {measure: Sa, period: measured, period_window: 1 s, levels: [0.3 g, 0.6 g]}\n"
                                       "duration: 0.05 s\n";
  const std::string cmd = "sweep " + (dir / "sweep.yaml").string() + " -o " + (dir / "out").string();
  const auto r = run_cli(dir, cmd);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("measuring T1"), std::string::npos) << r.out;
  const auto t = mdem::reports::read_sweep_table((dir / "out").string());
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& row : t.rows) EXPECT_NEAR(row.im / row.level, 1.0, 0.01);
  const mdem::h5::File f((dir / "out/period/run.h5").string(), mdem::h5::File::Mode::read);
  const auto time = f.read<double>("/series/time");
  const auto top = f.read<double>("/series/top_displacement");
  ASSERT_GT(time.size(), 100u);
  std::size_t first = 0;
  while (time[first] < 0.1) ++first;
  double mean = 0.0;
  for (std::size_t k = first; k < top.size(); ++k) mean += top[k];
  mean /= static_cast<double>(top.size() - first);
  double best = 0.0, f_peak = 0.0;
  for (double freq = 1.0; freq < 200.0; freq += 0.05) {
    double re = 0.0, im = 0.0;
    for (std::size_t k = first; k < top.size(); ++k) {
      re += (top[k] - mean) * std::cos(2 * M_PI * freq * time[k]);
      im += (top[k] - mean) * std::sin(2 * M_PI * freq * time[k]);
    }
    if (re * re + im * im > best) best = re * re + im * im, f_peak = freq;
  }
  ASSERT_GT(f_peak, 0.0);
  EXPECT_NEAR(t.period * f_peak, 1.0, 0.03) << "T1 " << t.period << " s, Fourier peak " << f_peak << " Hz";
  const auto again = run_cli(dir, cmd);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.out.find("measuring T1"), std::string::npos) << again.out;
  EXPECT_EQ(mdem::reports::read_sweep_table((dir / "out").string()).period, t.period);
}

// Hunt and fill, the rule alone: up by `step` from `start` until a run collapses (or `max` is
// passed), then `fill` runs halfway between the highest level that stood and the lowest that fell.
TEST(Sweep, HuntLevelsStepUpThenBisect) {
  const mdem::app::SweepSpec::Hunt h{0.2, 0.2, 1.0, 2};
  using Runs = std::vector<std::pair<double, bool>>;
  EXPECT_DOUBLE_EQ(*mdem::app::next_hunt_level(h, Runs{}), 0.2);
  EXPECT_DOUBLE_EQ(*mdem::app::next_hunt_level(h, Runs{{0.2, false}, {0.4, false}}), 0.6000000000000001);
  // 0.2·5 = 1.0 is max itself (kept, within rounding); the next is past it: no collapse up to max.
  EXPECT_NEAR(*mdem::app::next_hunt_level(h, Runs{{0.2, false}, {0.4, false}, {0.6, false}, {0.8, false}}), 1.0, 1e-12);
  EXPECT_FALSE(mdem::app::next_hunt_level(h, Runs{{0.2, false}, {0.4, false}, {0.6, false}, {0.8, false}, {1.0, false}}));
  // Collapse at 0.6: fill at 0.5, then (it stood) at 0.55, then done.
  EXPECT_DOUBLE_EQ(*mdem::app::next_hunt_level(h, Runs{{0.2, false}, {0.4, false}, {0.6, true}}), 0.5);
  EXPECT_DOUBLE_EQ(*mdem::app::next_hunt_level(h, Runs{{0.2, false}, {0.4, false}, {0.6, true}, {0.5, false}}), 0.55);
  EXPECT_FALSE(mdem::app::next_hunt_level(h, Runs{{0.2, false}, {0.4, false}, {0.6, true}, {0.5, false}, {0.55, true}}));
  // The first level collapses: the fill goes down towards zero.
  EXPECT_DOUBLE_EQ(*mdem::app::next_hunt_level(h, Runs{{0.2, true}}), 0.1);
}

// The hunt end to end: each record's runs follow the rule from their own outcomes, the table is
// sorted by level within a record, and a rerun keeps every run (nothing new is made).
TEST(Sweep, HuntAndFillRunsEachRecordUntilItCollapses) {
  const ScratchDir dir;
  write_block(dir);
  // A drift limit the block passes under strong shaking within 0.25 s (its drift at 3 g is ~6e-5).
  std::ofstream(dir / "sweep.yaml") << "scenario: block.yaml\n"
                                       "records: [" + kData + "ElCentro1940_IELC180.AT2, " + kData + "LOMAP-A02043.at2]\n"
                                       "intensity: {measure: PGA, hunt: {start: 1 g, step: 2 g, max: 9 g, fill: 2}}\n"
                                       "duration: 0.25 s\n"
                                       "collapse: {drift: 0.002 %}\n";
  const std::string cmd = "sweep " + (dir / "sweep.yaml").string() + " -o " + (dir / "out").string() + " --jobs 2";
  const auto r = run_cli(dir, cmd);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto t = mdem::reports::read_sweep_table((dir / "out").string());
  std::map<std::string, std::vector<std::pair<double, bool>>> by_record;
  for (const auto& row : t.rows) by_record[row.record].emplace_back(row.level, row.collapse);
  ASSERT_EQ(by_record.size(), 2u);
  const mdem::app::SweepSpec::Hunt h{1.0, 2.0, 9.0, 2};
  for (auto& [record, rows] : by_record) {
    EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end())) << record;
    // Replay the rule on this record's outcomes: it must make exactly the levels run.
    std::vector<std::pair<double, bool>> so_far;
    std::vector<double> made;
    while (const auto next = mdem::app::next_hunt_level(h, so_far)) {
      const auto it = std::find_if(rows.begin(), rows.end(), [&](const auto& p) { return std::abs(p.first - *next) < 1e-9; });
      ASSERT_NE(it, rows.end()) << record << ": no run at " << *next << " g";
      so_far.push_back(*it);
      made.push_back(*next);
    }
    EXPECT_EQ(made.size(), rows.size()) << record;
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [](const auto& p) { return p.second; })) << record << " never collapsed";
  }
  const auto again = run_cli(dir, cmd);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find(std::to_string(t.rows.size()) + " finished earlier (kept), 0 to run"), std::string::npos) << again.out;
}
