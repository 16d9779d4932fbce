// `mdem run` as users meet it when things go wrong (docs/robustness.md): SIGTERM and kill -9
// mid-run, then --resume, give the same run.h5 as an uninterrupted run; a full disk stops the run
// and keeps the last checkpoint; truncated files are reported as damaged; an unstable run is
// stopped and marked incomplete; a bad output path is refused before the run starts.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "mdem/input_error.hpp"
#include "reports/run_file.hpp"

namespace fs = std::filesystem;

namespace {

fs::path work_dir() {
  const fs::path dir = fs::temp_directory_path() / ("mdem_resume_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// tests/data/block-inline.yaml, compressed ten times slower for 50 times longer: ~45 000 steps,
// about a second and a half, with cracks along the way.
std::string slow_block(const std::string& extra = "") {
  std::string text = read_text(fs::path(MDEM_TEST_DATA) / "block-inline.yaml");
  replace(text, "velocity: 0.5 m/s", "velocity: 0.05 m/s");
  replace(text, "duration: 0.4 ms", "duration: 20 ms");
  replace(text, "frames_every: 0.1 ms, series_every: 10 us", "frames_every: 1 ms, series_every: 20 us");
  const fs::path path = work_dir() / ("slow-block-" + std::to_string(std::hash<std::string>{}(extra)) + ".yaml");
  std::ofstream(path) << text << extra;
  return path.string();
}

void remove_run(const std::string& path) {
  for (const char* ext : {"", ".partial", ".checkpoint", ".checkpoint.tmp"}) fs::remove(path + ext);
}

// Starts mdem with stdout and stderr into `log`; a file-size limit (bytes) stands in for a full disk.
pid_t spawn(const std::vector<std::string>& args, const std::string& log, rlim_t file_size_limit = 0) {
  std::vector<std::string> all = {MDEM_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) { ::dup2(fd, 1); ::dup2(fd, 2); }
    if (file_size_limit > 0) {
      const rlimit lim{file_size_limit, file_size_limit};
      ::setrlimit(RLIMIT_FSIZE, &lim);
      ::signal(SIGXFSZ, SIG_IGN);  // writes past the limit fail with EFBIG, as on a full disk
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

struct Exit {
  int code = -1;    // exit status, or −1 when killed by a signal
  int signal = 0;
};

Exit wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  Exit e;
  if (WIFEXITED(status)) e.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  return e;
}

struct Result {
  int code;
  std::string output;
};

Result run_mdem(const std::vector<std::string>& args, rlim_t file_size_limit = 0) {
  const std::string log = (work_dir() / "mdem.log").string();
  const Exit e = wait_for(spawn(args, log, file_size_limit));
  return {e.code, read_text(log)};
}

bool wait_for_file(const std::string& path, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// Every frame, series and crack dataset the reports reader knows, compared exactly.
void expect_same_run(const std::string& a, const std::string& b) {
  const mdem::reports::RunFile x(a), y(b);
  EXPECT_TRUE(x.meta().complete && y.meta().complete);
  EXPECT_EQ(x.meta().steps, y.meta().steps);
  EXPECT_EQ(x.radius(), y.radius());
  EXPECT_EQ(x.bond_i(), y.bond_i());
  ASSERT_EQ(x.frame_times(), y.frame_times());
  ASSERT_GT(x.frame_count(), 10u);
  for (std::size_t f = 0; f < x.frame_count(); ++f) {
    EXPECT_EQ(x.frame_position(f), y.frame_position(f)) << "frame " << f;
    EXPECT_EQ(x.frame_velocity(f), y.frame_velocity(f)) << "frame " << f;
    EXPECT_EQ(x.frame_bond_state(f), y.frame_bond_state(f)) << "frame " << f;
    EXPECT_EQ(x.frame_bond_normal_force(f), y.frame_bond_normal_force(f)) << "frame " << f;
    const auto cx = x.frame_contacts(f), cy = y.frame_contacts(f);
    EXPECT_EQ(cx.i, cy.i) << "frame " << f;
    EXPECT_EQ(cx.j, cy.j) << "frame " << f;
    EXPECT_EQ(cx.normal_force, cy.normal_force) << "frame " << f;
  }
  EXPECT_EQ(x.series_time(), y.series_time());
  for (const char* s : {"ground_acceleration", "ground_displacement", "base_shear", "top_displacement", "kinetic_energy",
                        "strain_energy", "cracks_tension", "cracks_shear", "platen_force", "platen_displacement",
                        "lateral_strain"})
    EXPECT_EQ(x.series(s), y.series(s)) << s;
  for (const char* s : {"division_cracks_tension", "division_cracks_shear"}) {
    std::size_t cols_x = 0, cols_y = 0;
    EXPECT_EQ(x.series_matrix(s, cols_x), y.series_matrix(s, cols_y)) << s;
    EXPECT_EQ(cols_x, cols_y);
  }
  ASSERT_GT(x.cracks().size(), 0u);
  EXPECT_EQ(x.cracks().time, y.cracks().time);
  EXPECT_EQ(x.cracks().bond, y.cracks().bond);
  EXPECT_EQ(x.cracks().cause, y.cracks().cause);
  EXPECT_EQ(x.cracks().x, y.cracks().x);
  EXPECT_EQ(x.cracks().z, y.cracks().z);
}

std::string reference(const std::string& scenario) {
  const std::string ref = (work_dir() / "reference.h5").string();
  remove_run(ref);
  const Result r = run_mdem({"run", scenario, "-o", ref, "-q", "--checkpoint-every", "off"});
  EXPECT_EQ(r.code, 0) << r.output;
  return ref;
}

// The scratch folder goes when the test program ends.
class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(work_dir(), ec);
  }
};
const auto* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

}  // namespace

TEST(Resume, SigtermMidRunLeavesAResumableFile) {
  const std::string scenario = slow_block();
  const std::string ref = reference(scenario);
  const std::string out = (work_dir() / "sigterm.h5").string();
  remove_run(out);
  const std::string log = (work_dir() / "sigterm.log").string();
  const pid_t pid = spawn({"run", scenario, "-o", out, "-q", "--checkpoint-every", "2000"}, log);
  ASSERT_TRUE(wait_for_file(out + ".checkpoint", 30.0)) << read_text(log);
  // Twice, as a batch scheduler (every process of the job) and `mdem sweep` (its runs) both
  // send it: the second, once the first is being handled, must not cost the checkpoint.
  ::kill(pid, SIGTERM);
  for (int k = 0; k < 200 && read_text(log).find("mdem: stopping") == std::string::npos; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGTERM);
  const Exit e = wait_for(pid);
  const std::string said = read_text(log);
  ASSERT_EQ(e.code, 3) << said;
  EXPECT_NE(said.find("mdem run --resume " + out), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  {
    const mdem::reports::RunFile stopped(out);  // closed cleanly: readable as it is
    EXPECT_FALSE(stopped.meta().complete);
    EXPECT_EQ(stopped.meta().status, "interrupted");
    EXPECT_GT(stopped.frame_count(), 1u);
  }
  const Result resumed = run_mdem({"run", "--resume", out, "-q"});
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming from " + out + " at step"), std::string::npos) << resumed.output;
  EXPECT_FALSE(fs::exists(out + ".checkpoint"));
  expect_same_run(ref, out);
}

TEST(Resume, KillNineAtRandomMomentsLosesAtMostOneCheckpointInterval) {
  const std::string scenario = slow_block();
  const std::string ref = reference(scenario);
  const std::string out = (work_dir() / "killed.h5").string();
  std::mt19937 rng(7);
  for (int round = 0; round < 3; ++round) {
    remove_run(out);
    const std::string log = (work_dir() / "killed.log").string();
    const pid_t pid = spawn({"run", scenario, "-o", out, "-q", "--checkpoint-every", "1500"}, log);
    ASSERT_TRUE(wait_for_file(out + ".checkpoint", 30.0)) << read_text(log);
    // Anywhere: mid-step, mid-append, mid-checkpoint copy.
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 300)(rng)));
    ::kill(pid, SIGKILL);
    const Exit e = wait_for(pid);
    ASSERT_EQ(e.signal, SIGKILL) << "the run ended before it was killed: " << read_text(log);
    ASSERT_TRUE(fs::exists(out + ".checkpoint"));
    EXPECT_FALSE(fs::exists(out)) << "nothing may pass for a finished run";
    {
      const mdem::reports::RunFile last(out + ".checkpoint");  // the checkpoint opens as a run file
      EXPECT_FALSE(last.meta().complete);
      EXPECT_EQ(last.meta().status, "checkpoint");
    }
    const Result resumed = run_mdem({"run", "--resume", out, "-q"});
    ASSERT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("resuming from " + out + ".checkpoint"), std::string::npos) << resumed.output;
    expect_same_run(ref, out);
  }
}

TEST(Resume, FullDiskStopsTheRunAndKeepsTheLastCheckpoint) {
  const std::string scenario = slow_block();
  const std::string ref = reference(scenario);
  const std::string out = (work_dir() / "full.h5").string();
  remove_run(out);
  // No file may grow past 5/6 of the finished run's size: frames and series are written at a
  // steady rate, so the output (or a checkpoint copy, which is larger by the state) fails about
  // 5/6 of the way through, after some 35 of the ~45 checkpoints. Taken from the reference, not a
  // byte count, so it holds when the file's layout changes.
  const auto limit = static_cast<rlim_t>(fs::file_size(ref) * 5 / 6);
  const Result full = run_mdem({"run", scenario, "-o", out, "-q", "--checkpoint-every", "1000"}, limit);
  ASSERT_EQ(full.code, 5) << full.output;
  EXPECT_NE(full.output.find("output failed"), std::string::npos) << full.output;
  EXPECT_NE(full.output.find("mdem run --resume " + out), std::string::npos) << full.output;
  EXPECT_FALSE(fs::exists(out)) << "a file that could not be written must not take the final name";
  EXPECT_FALSE(fs::exists(out + ".checkpoint.tmp"));
  ASSERT_TRUE(fs::exists(out + ".checkpoint"));
  const Result resumed = run_mdem({"run", "--resume", out, "-q"});  // room again
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  expect_same_run(ref, out);
}

TEST(Resume, TruncatedFileIsReportedDamagedNotReadAsValid) {
  const std::string out = (work_dir() / "whole.h5").string();
  remove_run(out);
  const Result r = run_mdem({"run", std::string(MDEM_TEST_DATA) + "/block-inline.yaml", "-o", out, "-q"});
  ASSERT_EQ(r.code, 0) << r.output;
  const Result complete = run_mdem({"run", "--resume", out});
  EXPECT_EQ(complete.code, 2);
  EXPECT_NE(complete.output.find("complete"), std::string::npos) << complete.output;
  const auto size = fs::file_size(out);
  std::mt19937_64 rng(99);
  const std::string cut = (work_dir() / "cut.h5").string();
  for (int k = 0; k < 6; ++k) {
    const auto at = std::uniform_int_distribution<uintmax_t>(0, size - 1)(rng);
    remove_run(cut);
    fs::copy_file(out, cut);
    fs::resize_file(cut, at);
    const Result resumed = run_mdem({"run", "--resume", cut});
    EXPECT_EQ(resumed.code, 2) << at << ": " << resumed.output;
    EXPECT_NE(resumed.output.find("damaged"), std::string::npos) << at << ": " << resumed.output;
    try {
      const mdem::reports::RunFile f(cut);
      ADD_FAILURE() << "the reports reader took a file cut at byte " << at << " of " << size << " as valid";
    } catch (const mdem::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(cut + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(Resume, UnstableRunIsStoppedWithStepAndDiscAndMarkedIncomplete) {
  const std::string scenario = slow_block("time_step: {factor: 5}\n");
  const std::string out = (work_dir() / "unstable.h5").string();
  remove_run(out);
  const Result r = run_mdem({"run", scenario, "-o", out, "-q"});
  EXPECT_EQ(r.code, 4) << r.output;
  for (const char* word : {"unstable at step ", "disc ", "dt = ", "time_step.factor"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word << " in " << r.output;
  const mdem::reports::RunFile f(out);
  EXPECT_FALSE(f.meta().complete);
  EXPECT_TRUE(f.meta().has_complete);
  EXPECT_EQ(f.meta().status.rfind("unstable: unstable at step ", 0), 0u) << f.meta().status;
  EXPECT_GE(f.frame_count(), 2u);
}

TEST(Resume, BadOutputIsRefusedBeforeTheRunStarts) {
  const std::string scenario = std::string(MDEM_TEST_DATA) + "/block-inline.yaml";
  const Result missing = run_mdem({"run", scenario, "-o", "/nonexistent-folder/run.h5"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("does not exist"), std::string::npos) << missing.output;
  EXPECT_EQ(missing.output.find("mdem run:"), std::string::npos) << "the run must not start";
  // Named like a run (a .txt name is refused by its name alone, tests/app/test_output_paths.cpp).
  const std::string notes = (work_dir() / "notes.h5").string();
  std::ofstream(notes) << "precious\n";
  const Result typo = run_mdem({"run", scenario, "-o", notes});
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.output.find("not an HDF5 file"), std::string::npos) << typo.output;
  EXPECT_EQ(read_text(notes), "precious\n");
  const Result cadence = run_mdem({"run", scenario, "--checkpoint-every", "5 parsecs"});
  EXPECT_EQ(cadence.code, 2);
  EXPECT_NE(cadence.output.find("--checkpoint-every"), std::string::npos) << cadence.output;
  const Result nothing = run_mdem({"run", "--resume", (work_dir() / "never-ran.h5").string()});
  EXPECT_EQ(nothing.code, 2);
  EXPECT_NE(nothing.output.find("no such file"), std::string::npos) << nothing.output;
}
