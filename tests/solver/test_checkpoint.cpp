// Checkpoints and resume (docs/robustness.md): a run stopped and resumed, any number of times and
// on any thread count, writes the same datasets byte for byte as one that ran through; damaged
// checkpoints and changed inputs are refused; the watchdog stops a run forced unstable.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "h5_read.hpp"
#include "mdem/input_error.hpp"
#include "solver/run.hpp"
#include "test_models.hpp"

using namespace mdem;
namespace fs = std::filesystem;

namespace {

// The block of test_run_file.cpp with gravity as well: gravity and a moving platen both feed
// the energy account (~500 steps).
solver::Model compressed_block(int threads, double cohesion = 30.0) {
  return fixtures::compressed_block(threads, cohesion, 9.81, 2e-3);
}

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mdem_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

void remove_run(const std::string& path) {
  for (const char* ext : {"", ".partial", ".checkpoint", ".checkpoint.tmp"}) fs::remove(path + ext);
}

solver::RunOptions options(const std::string& path) {
  solver::RunOptions opt;
  opt.output = path;
  opt.frames_every = 5e-5;
  opt.series_every = 1e-5;
  return opt;
}

// Runs from the start (or from the checkpoint of `path` when resume) until stop_at (0: the end).
solver::RunOutcome run_part(const std::string& path, bool resume, int64_t stop_at, int threads = 1,
                            int64_t checkpoint_steps = 0) {
  solver::Simulation sim(compressed_block(threads));
  solver::RunOptions opt = options(path);
  opt.stop_at_step = stop_at;
  opt.checkpoint_steps = checkpoint_steps;
  if (resume) opt.resume_from = solver::find_resume_point(path).source;
  return solver::run(sim, opt);
}


void expect_same_datasets(const std::string& a, const std::string& b) {
  for (const auto& name : fixtures::kContractDatasets) {
    const auto x = fixtures::read_dataset(a, name), y = fixtures::read_dataset(b, name);
    ASSERT_TRUE(x.exists && y.exists) << name;
    EXPECT_EQ(x.dims, y.dims) << name;
    EXPECT_TRUE(x.bytes == y.bytes) << name << " differs from the uninterrupted run";
  }
}

std::string meta_string(const std::string& file, const std::string& name) {
  std::string out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t a = H5Aopen_by_name(f, "/meta", name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a >= 0) {
    const hid_t t = H5Aget_type(a);
    char* p = nullptr;
    if (H5Aread(a, t, &p) >= 0 && p) {
      out = p;
      H5free_memory(p);
    }
    H5Tclose(t);
    H5Aclose(a);
  }
  H5Fclose(f);
  return out;
}

int64_t meta_int(const std::string& file, const std::string& name) {
  int64_t v = -1;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  const hid_t a = H5Aopen_by_name(f, "/meta", name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
  }
  H5Fclose(f);
  return v;
}

const std::string& reference() {
  static const std::string path = [] {
    const std::string p = temp_path("reference.h5");
    remove_run(p);
    const auto out = run_part(p, false, 0);
    EXPECT_EQ(out.status, "finished");
    return p;
  }();
  return path;
}

// The scratch folder goes when the test program ends.
class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(fs::path(temp_path("x")).parent_path(), ec);
  }
};
const auto* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

}  // namespace

TEST(Checkpoint, StoppedTwiceAndResumedEqualsUninterrupted) {
  const std::string& ref = reference();
  ASSERT_GT(fixtures::read_dataset(ref, "/cracks/time").dims.at(0), 0u);
  const std::string path = temp_path("stopped.h5");
  remove_run(path);
  // Periodic checkpoints every 100 steps close, copy and reopen the file on the way.
  const auto first = run_part(path, false, 117, 1, 40);
  EXPECT_EQ(first.status, "interrupted");
  EXPECT_TRUE(first.resumable);
  EXPECT_EQ(first.steps, 117);
  EXPECT_GT(first.checkpoints, 0);
  EXPECT_EQ(meta_string(path, "status"), "interrupted");
  EXPECT_EQ(meta_int(path, "complete"), 0);
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_FALSE(fs::exists(path + ".checkpoint")) << "the stopped file itself is further on";
  // Second leg on two threads (results do not depend on the count), stopped again.
  const auto second = run_part(path, true, 290, 2);
  EXPECT_EQ(second.status, "interrupted");
  EXPECT_EQ(second.steps, 290);
  const auto last = run_part(path, true, 0);
  EXPECT_EQ(last.status, "finished");
  EXPECT_TRUE(last.complete);
  EXPECT_EQ(meta_int(path, "complete"), 1);
  EXPECT_EQ(meta_int(path, "steps"), meta_int(ref, "steps"));
  EXPECT_FALSE(fs::exists(path + ".checkpoint"));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_FALSE(fixtures::read_dataset(path, "/checkpoint/kinematics").exists) << "a finished file carries no checkpoint";
  expect_same_datasets(ref, path);
}

TEST(Checkpoint, ResumesFromTheFurthestCheckpointAfterACrash) {
  const std::string& ref = reference();
  const std::string path = temp_path("crashed.h5");
  const std::string early = temp_path("early.h5");
  remove_run(path);
  ASSERT_EQ(run_part(path, false, 150).status, "interrupted");
  fs::copy_file(path, early, fs::copy_options::overwrite_existing);
  ASSERT_EQ(run_part(path, true, 300).status, "interrupted");
  // As a kill -9 leaves it: the periodic checkpoint beside a damaged NAME.partial, and an older
  // stopped NAME from an earlier leg.
  fs::rename(path, path + ".checkpoint");
  fs::copy_file(early, path);
  std::ofstream(path + ".partial") << "half-written garbage";
  const solver::ResumePoint from = solver::find_resume_point(path);
  EXPECT_EQ(from.source, path + ".checkpoint");
  EXPECT_EQ(from.steps, 300);
  ASSERT_EQ(from.notes.size(), 1u);
  EXPECT_NE(from.notes[0].find("older checkpoint"), std::string::npos) << from.notes[0];
  const auto out = run_part(path, true, 0);
  EXPECT_EQ(out.status, "finished");
  EXPECT_FALSE(fs::exists(path + ".checkpoint"));
  expect_same_datasets(ref, path);
}

TEST(Checkpoint, FileTruncatedAtRandomBytesIsReportedDamaged) {
  const std::string path = temp_path("whole.h5");
  remove_run(path);
  ASSERT_EQ(run_part(path, false, 250).status, "interrupted");
  ASSERT_NO_THROW(solver::find_resume_point(path));
  const auto size = fs::file_size(path);
  std::mt19937_64 rng(20240611);
  std::vector<uintmax_t> cuts = {0, 1, 8, 100, 511, size / 2, size - 1};
  for (int k = 0; k < 20; ++k) cuts.push_back(std::uniform_int_distribution<uintmax_t>(0, size - 1)(rng));
  const std::string cut = temp_path("cut.h5");
  for (uintmax_t at : cuts) {
    remove_run(cut);
    fs::copy_file(path, cut);
    fs::resize_file(cut, at);
    try {
      solver::find_resume_point(cut);
      ADD_FAILURE() << "truncated at byte " << at << " of " << size << " was taken as valid";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << at << ": " << e.what();
    }
    EXPECT_FALSE(fixtures::read_dataset(cut, "/frames/time").exists) << "HDF5 opened a file cut at byte " << at;
  }
}

TEST(Checkpoint, ChangedCheckpointDataIsRefused) {
  const std::string path = temp_path("tampered.h5");
  remove_run(path);
  ASSERT_EQ(run_part(path, false, 200).status, "interrupted");
  {  // one velocity changed in place, as a bit flip on disk would
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t ds = H5Dopen2(f, "/checkpoint/kinematics", H5P_DEFAULT);  // x, z, vx, vz, omega, r per disc
    ASSERT_GE(ds, 0);
    std::vector<double> kin(6 * static_cast<std::size_t>(fixtures::read_dataset(path, "/particles/radius").dims.at(0)));
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, kin.data());
    kin[6 * 100 + 2] += 1e-9;  // vx of disc 100
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, kin.data());
    H5Dclose(ds);
    H5Fclose(f);
  }
  try {
    solver::find_resume_point(path);
    ADD_FAILURE() << "a changed checkpoint was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, ResumeWithChangedInputsIsRefused) {
  const std::string path = temp_path("changed.h5");
  remove_run(path);
  ASSERT_EQ(run_part(path, false, 200).status, "interrupted");
  solver::Simulation sim(compressed_block(1, 31.0));  // cohesion changed since the run started
  solver::RunOptions opt = options(path);
  opt.resume_from = solver::find_resume_point(path).source;
  try {
    solver::run(sim, opt);
    ADD_FAILURE() << "resumed with another model";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("differs"), std::string::npos) << e.what();
  }
  EXPECT_EQ(meta_string(path, "status"), "interrupted") << "the stopped file is left as it was";
}

TEST(Watchdog, StopsARunForcedUnstable) {
  solver::Model model = compressed_block(1);
  model.settings.dt_factor = 5.0;
  const std::string path = temp_path("unstable.h5");
  remove_run(path);
  solver::Simulation sim(std::move(model));
  const auto out = solver::run(sim, options(path));
  EXPECT_FALSE(out.complete);
  EXPECT_EQ(out.status.rfind("unstable: unstable at step ", 0), 0u) << out.status;
  for (const char* word : {"disc ", ") m", "dt = "}) EXPECT_NE(out.status.find(word), std::string::npos) << out.status;
  EXPECT_LT(out.steps, static_cast<int64_t>(std::ceil(2e-3 / sim.dt())));
  EXPECT_EQ(meta_int(path, "complete"), 0);
  EXPECT_EQ(meta_string(path, "status"), out.status);
  EXPECT_GT(fixtures::read_dataset(path, "/frames/time").dims.at(0), 1u) << "the state where it stopped is kept";
  EXPECT_THROW(solver::find_resume_point(path), InputError) << "an unstable run is not resumable";
}

TEST(Output, ProblemsAreClearErrorsBeforeTheRun) {
  solver::Simulation sim(compressed_block(1));
  solver::RunOptions opt = options("/nonexistent-folder/run.h5");
  EXPECT_THROW(solver::check_output(sim, opt), InputError);
  opt.output = fs::temp_directory_path().string();  // a folder
  EXPECT_THROW(solver::check_output(sim, opt), InputError);
  const std::string text = temp_path("notes.txt");
  std::ofstream(text) << "precious notes\n";
  opt.output = text;  // e.g. -o scenario.yaml by mistake
  EXPECT_THROW(solver::check_output(sim, opt), InputError);
  opt.output = temp_path("fine.h5");
  remove_run(opt.output);
  EXPECT_NO_THROW(solver::check_output(sim, opt));
}

// A disc that falls off the model (here a ball in free fall from 10 m: the box reaches 10 m
// below its lowest point, 0 m, so it leaves at t = √(2·10/g) = 1.428 s) is frozen where the
// watchdog finds it (its check every 256 steps: step 1536), not the end of the run; it stays
// there, and a run interrupted after that and resumed keeps it frozen: the same file as without
// the interruption, and /meta lost_discs = 1 in both.
TEST(Checkpoint, DiscThatFallsOffTheModelIsFrozenAndStaysSoAcrossAResume) {
  const auto ball = [] {
    solver::Model m;
    m.assembly.add(0.0, 10.0, 0.01, m.assembly.division_index("ball"));
    m.materials = {fixtures::stiff_material(1e6, 1e5)};
    m.loads.gravity = 9.80665;
    m.settings.dt = 1e-3;
    m.settings.duration = 2.5;
    return m;
  };
  {
    solver::Simulation sim(ball());
    for (int k = 0; k < 2500; ++k) ASSERT_TRUE(sim.step()) << "step " << k << ": " << sim.instability();
    ASSERT_EQ(sim.lost_discs().size(), 1u);
    const solver::LostDisc& l = sim.lost_discs().front();
    EXPECT_EQ(l.disc, 0);
    EXPECT_NEAR(l.time, 1.536, 1e-12);
    EXPECT_NEAR(l.z, 10.0 - 0.5 * 9.80665 * 1.536 * 1.536, 1e-9);  // velocity Verlet is exact in free fall
    EXPECT_EQ(sim.discs().kin[0].z, l.z);                            // and it has not moved since
    EXPECT_EQ(sim.discs().kin[0].vz, 0.0);
    EXPECT_EQ(sim.observe().kinetic_energy, 0.0);
  }
  const std::string whole = temp_path("lost-whole.h5"), parts = temp_path("lost-parts.h5");
  remove_run(whole);
  remove_run(parts);
  const auto go = [&](const std::string& path, bool resume, int64_t stop_at) {
    solver::Simulation sim(ball());
    solver::RunOptions opt;
    opt.output = path;
    opt.frames_every = 0.1;
    opt.series_every = 0.01;
    opt.stop_at_step = stop_at;
    if (resume) opt.resume_from = solver::find_resume_point(path).source;
    return solver::run(sim, opt);
  };
  EXPECT_EQ(go(whole, false, 0).status, "finished");
  EXPECT_EQ(go(parts, false, 2000).status, "interrupted");
  EXPECT_EQ(go(parts, true, 0).status, "finished");
  EXPECT_EQ(meta_int(whole, "lost_discs"), 1);
  EXPECT_EQ(meta_int(parts, "lost_discs"), 1);
  for (const char* name : {"/frames/position", "/frames/velocity", "/series/kinetic_energy", "/series/time"}) {
    const auto x = fixtures::read_dataset(whole, name), y = fixtures::read_dataset(parts, name);
    ASSERT_TRUE(x.exists && y.exists) << name;
    EXPECT_TRUE(x.bytes == y.bytes) << name << " differs from the uninterrupted run";
  }
}

// A pore-spring crushed before the checkpoint unloads after it from its crushed length: the crush
// (Bonds::crush) is part of the checkpoint. Two discs thrown together on one curved spring
// (tests/solver/test_compression_curve.cpp) are stopped after the spring has crushed and before
// they part; resumed, they write what the uninterrupted run writes, byte for byte. A resume that
// lost the crush would unload along the curve from the rest length (the plateau given back) and
// send them apart faster.
TEST(Checkpoint, SpringCrushedBeforeTheCheckpointUnloadsFromItsCrushedLengthAfterIt) {
  const double r = 0.005, kn = 1e7, ep = 1e-3, shape = 1.5;
  const auto thrown = [&] {
    solver::Material mat = fixtures::stiff_material(kn, 0.0);
    mat.kn_contact = 0.0;
    mat.ks_contact = 0.0;
    mat.compression_peak_strain = ep;
    mat.compression_shape = shape;
    mat.alpha = 1.2;
    solver::Model model = fixtures::two_discs(r, 2.2 * r, mat, mat, true);
    model.loads.gravity = 0.0;
    const double m = mat.density * std::acos(-1.0) * r * r * 0.1;
    model.settings.dt = 2e-3 / std::sqrt(kn / (0.5 * m));
    model.settings.duration = 3000 * model.settings.dt;
    model.name = "thrown discs";
    model.scenario_text = "name: thrown discs\n";
    auto sim = std::make_unique<solver::Simulation>(std::move(model));
    const double L = 2.2 * r, peak = kn * L * ep / shape;
    const double v0 = std::sqrt(2.0 * 1.3 * 0.6 * peak * L * ep / (0.5 * m));  // past the peak: w_peak ≈ 0.6·peak·L·ε_p
    auto& d = const_cast<solver::Discs&>(sim->discs());
    d.kin[0].vx = 0.5 * v0;
    d.kin[1].vx = -0.5 * v0;
    return sim;
  };
  const int64_t stop = 1100;
  {  // at the stop the spring has crushed and the discs are still pressing on it
    auto sim = thrown();
    while (sim->steps() < stop) ASSERT_TRUE(sim->step());
    ASSERT_GT(sim->bonds().crush[0], 0.0);
    const double s = sim->bonds().rest_length[0] - (sim->discs().kin[1].x - sim->discs().kin[0].x);
    ASSERT_GT(s, sim->bonds().crush[0]) << "still on the curve";
    ASSERT_GT(sim->discs().kin[1].vx - sim->discs().kin[0].vx, 0.0) << "unloading";
  }
  const std::string whole = temp_path("crush-whole.h5"), parts = temp_path("crush-parts.h5");
  remove_run(whole);
  remove_run(parts);
  const auto go = [&](const std::string& path, bool resume, int64_t stop_at) {
    auto sim = thrown();
    solver::RunOptions opt = options(path);
    opt.frames_every = 100 * sim->dt();
    opt.series_every = 10 * sim->dt();
    opt.stop_at_step = stop_at;
    if (resume) opt.resume_from = solver::find_resume_point(path).source;
    return solver::run(*sim, opt);
  };
  EXPECT_EQ(go(whole, false, 0).status, "finished");
  EXPECT_EQ(go(parts, false, stop).status, "interrupted");
  EXPECT_EQ(go(parts, true, 0).status, "finished");
  expect_same_datasets(whole, parts);
  // The run did crush: its crushing work ends above zero (and the same in both, compared above).
  const auto crushing = fixtures::read_dataset(whole, "/series/crushing_work");
  ASSERT_TRUE(crushing.exists);
  ASSERT_GE(crushing.bytes.size(), sizeof(double));
  double last = 0.0;
  std::memcpy(&last, crushing.bytes.data() + crushing.bytes.size() - sizeof(double), sizeof(double));
  EXPECT_GT(last, 0.0);
}
