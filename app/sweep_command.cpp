// `mdem sweep` (see sweep_command.hpp, docs/sweep.md).
//
// Design note: each run is a child process (`mdem run ... --threads 1 --quiet`), not a call in
// this process. A run that crashes, is killed by the out-of-memory killer or by a test, takes
// only its own attempt with it: the sweep retries it once from its checkpoint and goes on. The
// children's run files are exactly those of `mdem run`, and so are the same whoever ran them
// (a local slot or an MPI rank). Under MPI, rank 0 keeps the queue and the table; every rank,
// rank 0 included, asks for the next run when its child is done (a dynamic queue: a long run
// holds back only its own rank).
#include "app/sweep_command.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#ifdef MDEM_WITH_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: Open MPI's deprecated C++ bindings need their own library
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "app/output_path.hpp"
#include "app/progress.hpp"
#include "app/sweep_file.hpp"
#include "h5/file.hpp"
#include "mdem/input_error.hpp"
#include "reports/report.hpp"
#include "reports/sweep_table.hpp"
#include "solver/run.hpp"
#include "solver/threads.hpp"

extern char** environ;

namespace mdem::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// How one child ended.
struct Attempt {
  int exit_status = -1;  // when it exited
  int signal = 0;        // when a signal ended it
  double wall = 0.0;     // s
};

enum class Outcome { finished, unstable, died, failed };

Outcome classify(const Attempt& a) {
  if (a.signal != 0) return Outcome::died;
  if (a.exit_status == 0) return Outcome::finished;
  if (a.exit_status == 4) return Outcome::unstable;
  if (a.exit_status == 3) return Outcome::died;  // stopped by SIGTERM/SIGINT with a checkpoint: resumable
  return Outcome::failed;
}

// SIGTERM or SIGINT to the sweep (a `kill`, a batch scheduler's cancel, Ctrl-C): the sweep
// passes SIGTERM on to its running children (each writes a resumable checkpoint and exits 3),
// waits for them, keeps the table of the runs that finished and exits 3. A rerun of the same
// command resumes the interrupted runs from their checkpoints.
volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int s) { g_stop_signal = s; }

void catch_stop_signals() {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
}

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

// The scenario copies and sweep.yaml: under NAME.partial, then renamed (a reader never sees half).
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw InputError(path.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw InputError(path.string() + ": cannot write (" + ec.message() + ")");
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60) : fmt::format("{}:{:02}", s / 60, s % 60);
}

// A run's child process, and the test hook MDEM_SWEEP_TEST_KILL=<run name>: that run's first
// attempt is killed (SIGKILL) once its first checkpoint is on disk, as a crash or the OOM
// killer would (tests/app/test_sweep.cpp).
class Child {
 public:
  Child(const std::string& exe, const fs::path& run_dir, bool resume, const std::string& checkpoint_every,
        bool first_attempt, const std::string& name) {
    const fs::path h5 = run_dir / "run.h5";
    checkpoint_ = h5.string() + ".checkpoint";
    const char* hook = std::getenv("MDEM_SWEEP_TEST_KILL");
    test_kill_ = first_attempt && hook != nullptr && name == hook;
    std::vector<std::string> args = {exe, "run"};
    if (resume) {
      args.insert(args.end(), {"--resume", h5.string()});
    } else {
      args.insert(args.end(), {(run_dir / "scenario.yaml").string(), "-o", h5.string(), "--force"});
    }
    args.insert(args.end(), {"--threads", "1", "--quiet", "--checkpoint-every", checkpoint_every});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // What the child prints goes to console.txt (its run.log has it too, once it opened it; a
    // child that dies before that leaves its last words here).
    const std::string console = (run_dir / "console.txt").string();
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, console.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    const int e = posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    started_ = Clock::now();
    if (e != 0) {
      pid_ = -1;
      spawn_error_ = std::strerror(e);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  Child(Child&&) = default;
  Child& operator=(Child&&) = default;

  // True once the child has ended; then `out` says how.
  bool poll(Attempt* out) {
    if (pid_ < 0) {
      out->exit_status = 127;
      out->wall = 0.0;
      return true;
    }
    std::error_code ec;
    if (test_kill_ && !kill_sent_ && fs::exists(checkpoint_, ec)) {
      ::kill(pid_, SIGKILL);
      kill_sent_ = true;
    }
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == 0) return false;
    out->wall = std::chrono::duration<double>(Clock::now() - started_).count();
    if (r < 0) {
      out->exit_status = 1;
    } else if (WIFSIGNALED(status)) {
      out->signal = WTERMSIG(status);
    } else {
      out->exit_status = WEXITSTATUS(status);
    }
    pid_ = -1;
    return true;
  }
  pid_t pid() const { return pid_; }
  const std::string& spawn_error() const { return spawn_error_; }
  // Asks the child to stop (SIGTERM: it checkpoints and exits 3) and waits for it.
  Attempt stop() {
    Attempt a;
    if (pid_ > 0) ::kill(pid_, SIGTERM);
    while (!poll(&a)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return a;
  }

 private:
  pid_t pid_ = -1;
  Clock::time_point started_;
  std::string checkpoint_, spawn_error_;
  bool test_kill_ = false, kill_sent_ = false;
};

// Waits for a child, polling (the test hook needs polls while it runs); with `stop_on_signal`,
// a stop signal stops the child (Child::stop).
Attempt wait_for(Child& c, bool stop_on_signal = false) {
  Attempt a;
  while (!c.poll(&a)) {
    if (stop_on_signal && g_stop_signal != 0) return c.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return a;
}

// Under mpirun (detected from the launcher's environment, so that a plain `mdem sweep` never
// starts MPI): MPI_Init on construction, MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession() {
    int launched = 0;
    for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
      if (const char* v = std::getenv(var)) launched = std::max(launched, std::atoi(v));
    if (launched <= 1) return;
#ifdef MDEM_WITH_MPI
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    active_ = true;
#else
    throw InputError("mdem sweep: started by mpirun with " + std::to_string(launched) +
                     " ranks, but this mdem was built without MPI (install libopenmpi-dev and rebuild); "
                     "without mpirun, --jobs N runs N runs at a time on this machine");
#endif
  }
  ~MpiSession() {
#ifdef MDEM_WITH_MPI
    if (active_) MPI_Finalize();
#endif
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return active_; }
  // Rank 0 cannot go on: says why and ends every rank (MPI_Abort); nothing without MPI.
  void abort_on(const std::exception& e) const {
#ifdef MDEM_WITH_MPI
    if (!active_) return;
    std::cerr << "mdem sweep: " << e.what() << "\nmdem sweep: stopping every rank\n" << std::flush;
    MPI_Abort(MPI_COMM_WORLD, 1);
#else
    (void)e;
#endif
  }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0 says whether it is ready (its output checks passed) to all ranks.
  bool broadcast_ok(bool ok) const {
#ifdef MDEM_WITH_MPI
    if (!active_) return ok;
    int v = ok ? 1 : 0;
    MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return v == 1;
#else
    return ok;
#endif
  }

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

#ifdef MDEM_WITH_MPI
constexpr int kTagAsk = 1;  // worker → rank 0: {job done or -1, exit status, signal, wall s, stop signal}
constexpr int kAskSize = 5;
constexpr int kTagJob = 2;  // rank 0 → worker: {job or kStop / kWait, resume 0/1, attempt}
constexpr int kTagName = 3;  // rank 0 → worker, after a job: its folder name under DIR/runs/
constexpr int kMaxName = 1024;
#endif
constexpr int kStop = -1;
constexpr int kWait = -2;


// The sweep as rank 0 (or a machine without MPI) runs it. Runs are jobs in the order they were
// made: all at once for levels, one after another per record and seed for a hunt.
class Sweep {
 public:
  Sweep(const SweepSpec& spec, fs::path dir) : spec_(spec), dir_(std::move(dir)) {
    table_.scenario = spec.scenario_as_given;
    table_.intensity_measure = measure_name(spec.measure);
    table_.period = spec.period;
    table_.collapse_definition =
        fmt::format("max drift > {:g}% or the run stopped unstable or its damage state is collapse", spec.collapse_drift * 100.0);
  }

  fs::path run_dir(std::size_t job) const { return dir_ / "runs" / jobs_[job].run.name; }
  const std::string& name(std::size_t job) const { return jobs_[job].run.name; }

  // The first runs (all of them for levels); the rows of runs an earlier sweep finished are
  // kept, and a hunt goes on from them.
  void scan() {
    std::error_code ec;
    if (fs::exists(dir_ / "sweep.h5", ec)) try {
        for (const auto& r : reports::read_sweep_table(dir_.string()).rows) earlier_wall_[r.run] = r.wall_time;
      } catch (const std::exception&) {
      }
    for (const SweepRun& run : sweep_runs(spec_)) add(run);
  }

  std::size_t kept() const { return kept_; }
  std::size_t total() const { return jobs_.size(); }
  bool has_pending() const { return !pending_.empty(); }

  // The next run to hand out: the run, whether it resumes, which attempt this is (1, 2).
  struct Next {
    std::size_t job;
    bool resume;
    int attempt;
  };
  Next next() {
    const std::size_t j = pending_.front();
    pending_.pop_front();
    JobState& js = jobs_[j];
    const fs::path h5 = run_dir(j) / "run.h5";
    bool resume = false;
    try {
      solver::find_resume_point(h5.string());
      resume = true;
    } catch (const std::exception&) {
    }
    js.resume = resume;
    ++js.attempts;
    return {j, resume, js.attempts};
  }

  // A child has ended: its row, or a second attempt.
  void ended(std::size_t j, const Attempt& a, const std::string& where) {
    jobs_[j].wall += a.wall;
    const Outcome o = classify(a);
    if (o == Outcome::died && jobs_[j].attempts < 2) {
      jobs_[j].retried = true;
      const std::string how =
          a.signal != 0 ? fmt::format("died by signal {} ({})", a.signal, ::strsignal(a.signal)) : "was stopped (exit 3)";
      std::cerr << "mdem sweep: run " << name(j) << where << " " << how << " after " << fmt::format("{:.1f}", a.wall)
                << " s; retrying it"
                << (has_checkpoint(j) ? " from its checkpoint (mdem run --resume)" : " from the start") << "\n";
      pending_.push_front(j);
      return;
    }
    std::string status = o == Outcome::finished ? "finished" : o == Outcome::unstable ? "unstable" : "failed";
    if (o == Outcome::died)
      std::cerr << "mdem sweep: run " << name(j) << where << " died again ("
                << (a.signal ? fmt::format("signal {}", a.signal) : std::string("exit 3")) << "); recorded as failed\n";
    if (o == Outcome::failed)
      std::cerr << "mdem sweep: run " << name(j) << where << " failed (exit status " << a.exit_status << "; see "
                << (run_dir(j) / "console.txt").string() << ")\n";
    jobs_[j].row = make_row(j, status, true);
    ++done_now_;
    if (jobs_[j].row->status == "failed") ++failed_;
    if (jobs_[j].retried) ++retried_;
    const reports::SweepRow r = *jobs_[j].row;
    const std::string run_name = name(j);  // jobs_ may grow in continue_hunt
    const bool retried = jobs_[j].retried;
    const double wall = jobs_[j].wall;
    continue_hunt(j);
    write_table();
    const std::size_t done = kept_ + done_now_, left = jobs_.size() - done;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    // A hunt does not know its total in advance: "so far", and no ETA.
    const std::string count = spec_.hunt ? fmt::format("{} runs done ({} made so far)", done, jobs_.size())
                                         : fmt::format("{}/{} runs done", done, jobs_.size());
    std::cerr << fmt::format("mdem sweep: {}, {} failed; {} {}{} in {:.1f} s: IM {:.3g} g, max drift {:.3g} %, {}{}{}",
                             count, failed_, run_name, r.status, retried ? " (retried)" : "",
                             wall, r.im, r.max_drift * 100.0, r.damage_state.empty() ? "-" : r.damage_state,
                             r.collapse ? ", collapse" : "",
                             left > 0 && !spec_.hunt
                                 ? ", ETA " + clock_text(elapsed / static_cast<double>(done_now_) * static_cast<double>(left))
                                 : "")
              << std::endl;
  }

  bool all_done() const {
    for (const auto& js : jobs_)
      if (!js.row) return false;
    return true;
  }

  // Rows in the order record, level, seed (for levels: the order the jobs were made in).
  void write_table() {
    std::vector<const JobState*> done;
    for (const auto& js : jobs_)
      if (js.row) done.push_back(&js);
    std::stable_sort(done.begin(), done.end(), [&](const JobState* a, const JobState* b) {
      if (a->run.record != b->run.record) return a->run.record < b->run.record;
      if (!spec_.hunt) return false;  // as made: the levels and seeds in the order given
      if (a->run.level != b->run.level) return a->run.level < b->run.level;
      return a->run.seed < b->run.seed;
    });
    table_.rows.clear();
    for (const JobState* js : done) table_.rows.push_back(*js->row);
    reports::write_sweep_table(dir_.string(), table_);
  }

  std::string totals() const {
    std::size_t finished = 0, unstable = 0, failed = 0, collapsed = 0;
    for (const auto& js : jobs_) {
      if (!js.row) continue;
      finished += js.row->status == "finished";
      unstable += js.row->status == "unstable";
      failed += js.row->status == "failed";
      collapsed += js.row->collapse;
    }
    return fmt::format("{} runs: {} finished, {} unstable, {} failed ({} retried, {} kept from before); {} collapsed",
                       jobs_.size(), finished, unstable, failed, retried_, kept_, collapsed);
  }

 private:
  struct JobState {
    SweepRun run;
    PreparedRun prepared;
    int attempts = 0;
    bool resume = false;  // the next attempt continues from a checkpoint
    bool retried = false;
    double wall = 0.0;    // s, all attempts
    std::optional<reports::SweepRow> row;
  };

  // A new job: kept when an earlier sweep finished it (and then a hunt goes on at once), else
  // its scenario copy is written and it waits for a slot.
  void add(const SweepRun& run) {
    const std::size_t j = jobs_.size();
    jobs_.push_back({});
    jobs_[j].run = run;
    jobs_[j].prepared = prepare_run(spec_, run);
    const fs::path rd = run_dir(j);
    const fs::path h5 = rd / "run.h5";
    std::error_code ec;
    std::optional<std::string> done;
    if (fs::exists(h5, ec)) try {
        const reports::RunDamage d = reports::run_damage(h5.string());
        if (d.complete) done = "finished";
        else if (d.status.rfind("unstable", 0) == 0) done = "unstable";
      } catch (const std::exception&) {
      }
    if (done) {
      const auto w = earlier_wall_.find(relative_h5(j));
      jobs_[j].wall = w == earlier_wall_.end() ? 0.0 : w->second;
      jobs_[j].row = make_row(j, *done, !fs::exists(rd / "summary.json", ec));
      ++kept_;
      continue_hunt(j);
      return;
    }
    fs::create_directories(rd);
    write_atomically(rd / "scenario.yaml", jobs_[j].prepared.scenario_text);
    pending_.push_back(j);
  }

  // After a row of a hunt: the next level of its record and seed, if the hunt goes on.
  void continue_hunt(std::size_t j) {
    if (!spec_.hunt) return;
    const SweepRun run = jobs_[j].run;
    std::vector<std::pair<double, bool>> so_far;
    for (const auto& js : jobs_)
      if (js.run.record == run.record && js.run.seed == run.seed) {
        if (!js.row) return;  // cannot happen: one run at a time per record and seed
        so_far.emplace_back(js.run.level, js.row->collapse);
      }
    if (const auto level = next_hunt_level(*spec_.hunt, so_far)) add(sweep_run(spec_, run.record, *level, run.seed));
  }

  std::string relative_h5(std::size_t j) const { return "runs/" + name(j) + "/run.h5"; }
  bool has_checkpoint(std::size_t j) const {
    try {
      solver::find_resume_point((run_dir(j) / "run.h5").string());
      return true;
    } catch (const std::exception&) {
      return false;
    }
  }

  reports::SweepRow make_row(std::size_t j, const std::string& status, bool write_summary) {
    const JobState& js = jobs_[j];
    reports::SweepRow r;
    r.record = spec_.records[js.run.record].name;
    r.level = js.run.level;
    r.seed = js.run.seed;
    r.im = js.prepared.im;
    r.status = status;
    r.wall_time = js.wall;
    r.run = relative_h5(j);
    if (status != "failed") {
      try {
        const reports::RunDamage d = reports::run_damage((run_dir(j) / "run.h5").string(),
                                                         write_summary ? (run_dir(j) / "summary.json").string() : "");
        r.max_drift = d.max_drift;
        r.residual_drift = d.residual_drift;
        r.damage_index = d.damage_index;
        r.peak_base_shear = d.peak_base_shear;
        r.damage_state = d.damage_state;
      } catch (const std::exception& e) {
        std::cerr << "mdem sweep: run " << name(j) << ": its run.h5 cannot be summarized (" << e.what()
                  << "); recorded as failed\n";
        r.status = "failed";
      }
    }
    r.collapse = r.status == "unstable" || r.damage_state == "collapse" || r.max_drift > spec_.collapse_drift;
    return r;
  }

  const SweepSpec& spec_;
  fs::path dir_;
  std::vector<JobState> jobs_;
  std::deque<std::size_t> pending_;
  std::map<std::string, double> earlier_wall_;  // run → wall time, from the table of an earlier sweep
  reports::SweepTable table_;
  std::size_t kept_ = 0, done_now_ = 0, failed_ = 0, retried_ = 0;
  Clock::time_point start_ = Clock::now();
};

// DIR is new, empty, or a sweep folder of this same sweep file (then the sweep resumes);
// anything else is refused. --force starts over (only the sweep's own files are removed).
void check_sweep_folder(const fs::path& dir, const std::string& sweep_text, bool force) {
  std::error_code ec;
  const std::string at = "-o " + dir.string() + ": ";
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw InputError(at + "not a folder; give a folder for the sweep (it holds runs/ and sweep.h5)");
  const fs::path copy = dir / "sweep.yaml";
  if (!fs::exists(copy, ec)) {
    bool empty = true;  // but for the lock this sweep holds
    for (const auto& e : fs::directory_iterator(dir, ec)) empty = empty && e.path().filename() == "sweep.lock";
    if (!empty)
      throw InputError(at + "holds files that are not an mdem sweep (no sweep.yaml); not writing there");
    return;
  }
  if (force) {
    for (const char* name : {"runs", "sweep.h5", "sweep.csv", "sweep.yaml", "sweep.log", "period"}) fs::remove_all(dir / name, ec);
    return;
  }
  if (read_text(copy) != sweep_text)
    throw InputError(at + "holds another sweep (its sweep.yaml differs from this one); use another folder, or --force "
                          "to start this one over in it");
}

// `period: measured`: T₁ from a small-amplitude run of the structure, DIR/period/run.h5 (kept:
// a rerun of the same sweep reads it again instead of running it).
double measure_period(const SweepSpec& spec, const fs::path& dir, const std::string& exe) {
  const fs::path pd = dir / "period";
  const fs::path h5 = pd / "run.h5";
  const std::string text = period_run_text(spec);
  fs::create_directories(pd);
  bool done = false;
  std::error_code ec;
  if (fs::exists(h5, ec) && read_text(pd / "scenario.yaml") == text) try {
      const h5::File f(h5.string(), h5::File::Mode::read);
      done = f.attr_int("/meta", "complete").value_or(0) == 1;
    } catch (const std::exception&) {
    }
  if (!done) {
    write_atomically(pd / "scenario.yaml", text);
    std::cout << "mdem sweep: measuring T1: " << spec.period_window_text
              << " of free vibration after a one-cycle ground pulse (0.05 g, 20 ms) in " << pd.string() << std::endl;
    Child c(exe, pd, false, "off", false, "");
    const Attempt a = wait_for(c);
    if (a.signal != 0 || a.exit_status != 0)
      throw std::runtime_error("intensity.period: measured: the free-vibration run " +
                               (a.signal ? "died by signal " + std::to_string(a.signal)
                                         : "ended with exit status " + std::to_string(a.exit_status)) +
                               "; see " + (pd / "console.txt").string() + ", or give T1");
  }
  const h5::File f(h5.string(), h5::File::Mode::read);
  return free_vibration_period(f.read<double>("/series/time"), f.read<double>("/series/top_displacement"));
}

#ifdef MDEM_WITH_MPI
void worker_loop(const std::string& exe, const fs::path& dir, const std::string& checkpoint_every) {
  double ask[kAskSize] = {-1.0, 0.0, 0.0, 0.0, 0.0};
  while (true) {
    ask[4] = g_stop_signal;  // a signalled rank stops the sweep: rank 0 then hands out no more
    MPI_Send(ask, kAskSize, MPI_DOUBLE, 0, kTagAsk, MPI_COMM_WORLD);
    int job[3] = {kStop, 0, 0};
    MPI_Recv(job, 3, MPI_INT, 0, kTagJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (job[0] == kStop) return;
    ask[0] = -1.0;
    if (job[0] == kWait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      continue;
    }
    char name[kMaxName] = {};
    MPI_Recv(name, kMaxName, MPI_CHAR, 0, kTagName, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::string run(name, strnlen(name, kMaxName));
    Child c(exe, dir / "runs" / run, job[1] == 1, checkpoint_every, job[2] == 1, run);
    const Attempt a = wait_for(c, true);  // its stop, if any, goes to rank 0 in ask[4]
    ask[0] = static_cast<double>(job[0]);
    ask[1] = a.exit_status;
    ask[2] = a.signal;
    ask[3] = a.wall;
  }
}
#endif

}  // namespace

std::string mpi_library_version() {
#ifdef MDEM_WITH_MPI
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int n = 0;
  MPI_Get_library_version(text, &n);
  std::string s(text, static_cast<std::size_t>(n));
  const auto comma = s.find(',');
  return comma == std::string::npos ? s : s.substr(0, comma);
#else
  return "";
#endif
}

int sweep_command(const SweepArgs& args) {
  const MpiSession mpi;
  SweepSpec spec = read_sweep_file(args.sweep_file);
  const fs::path dir = fs::absolute(args.output).lexically_normal();
  const std::string exe = self_exe();
  if (mpi.active() && args.jobs > 0)
    throw InputError("--jobs: under mpirun each rank runs one run at a time; start more ranks (mpirun -n N) instead");

#ifdef MDEM_WITH_MPI
  if (mpi.active() && mpi.rank() != 0) {
    if (!mpi.broadcast_ok(true)) return 2;  // rank 0 said why
    catch_stop_signals();  // a signalled worker stops its run and tells rank 0 (worker_loop)
    worker_loop(exe, dir, spec.checkpoint_every);
    return 0;
  }
#endif

  // Rank 0, or the only process.
  std::optional<OutputLock> lock;
  std::optional<RunLog> log;
  std::optional<Sweep> sweep;
  try {
    const std::string sweep_text = read_text(args.sweep_file);
    check_sweep_folder(dir, sweep_text, args.force);
    fs::create_directories(dir);
    lock.emplace((dir / "sweep.lock").string(), dir.string(), "sweep");
    check_sweep_folder(dir, sweep_text, false);  // again, now that it is ours
    log.emplace();
    if (!log->open((dir / "sweep.log").string(), true))
      std::cerr << "warning: " << (dir / "sweep.log").string() << " cannot be written; the sweep keeps no log\n";
    log->line("mdem " + std::string(MDEM_VERSION) + " sweep" + (args.command_line.empty() ? "" : ": " + args.command_line));
    write_atomically(dir / "sweep.yaml", sweep_text);
    if (spec.period_measured) {
      set_period(spec, measure_period(spec, dir, exe));
      std::cout << fmt::format("mdem sweep: T1 = {:.4g} s (measured, {})", spec.period, (dir / "period/run.h5").string())
                << std::endl;
    }
    sweep.emplace(spec, dir);
    sweep->scan();
  } catch (...) {
    mpi.broadcast_ok(false);
    throw;
  }
  mpi.broadcast_ok(true);

  const int slots = mpi.active() ? 1 : (args.jobs > 0 ? args.jobs : solver::usable_cores().count);
  const std::string what =
      spec.hunt ? fmt::format("hunt and fill: {} records x {} seeds, from {:g} g by {:g} g up to {:g} g, then {} fills",
                              spec.records.size(), spec.seeds.size(), spec.hunt->start, spec.hunt->step, spec.hunt->max,
                              spec.hunt->fill)
                : fmt::format("{} runs ({} records x {} levels x {} seeds)", sweep->total(), spec.records.size(),
                              spec.levels.size(), spec.seeds.size());
  std::cout << "mdem sweep: " << what << " of " << spec.scenario << "\n  "
            << (sweep->kept() > 0 ? std::to_string(sweep->kept()) + " finished earlier (kept), " : "")
            << sweep->total() - sweep->kept() << " to run" << (spec.hunt ? " so far" : "") << "; "
            << (mpi.active() ? std::to_string(mpi.size()) + " MPI ranks, one run each at a time"
                             : std::to_string(slots) + " at a time on this machine")
            << "; into " << dir.string() << std::endl;
  if (sweep->kept() > 0) sweep->write_table();

  std::vector<std::pair<std::size_t, Child>> local;
  std::map<int, std::size_t> remote;  // rank → its run
  int workers_left = mpi.active() ? mpi.size() - 1 : 0;
  bool stopping = false;
  int interrupted = 0;
  catch_stop_signals();
  try {
    while (true) {
      bool busy = false;
      if (g_stop_signal != 0 && !stopping) {
        stopping = true;
        std::cerr << "mdem sweep: " << ::strsignal(g_stop_signal) << ": stopping the runs under way (SIGTERM: each keeps a checkpoint)"
                  << std::endl;
        for (auto& [job, child] : local) {
          child.stop();
          ++interrupted;
        }
        local.clear();
      }
      for (std::size_t k = 0; k < local.size();) {
        Attempt a;
        if (local[k].second.poll(&a)) {
          if (!local[k].second.spawn_error().empty())
            std::cerr << "mdem sweep: cannot start " << exe << ": " << local[k].second.spawn_error() << "\n";
          const std::size_t j = local[k].first;
          local.erase(local.begin() + static_cast<std::ptrdiff_t>(k));
          sweep->ended(j, a, "");
          busy = true;
        } else {
          ++k;
        }
      }
      while (!stopping && static_cast<int>(local.size()) < slots && sweep->has_pending()) {
        const auto n = sweep->next();
        local.emplace_back(n.job, Child(exe, sweep->run_dir(n.job), n.resume, spec.checkpoint_every, n.attempt == 1,
                                        sweep->name(n.job)));
        busy = true;
      }
#ifdef MDEM_WITH_MPI
      if (mpi.active()) {
        int flag = 0;
        MPI_Status st;
        while (MPI_Iprobe(MPI_ANY_SOURCE, kTagAsk, MPI_COMM_WORLD, &flag, &st), flag) {
          double ask[kAskSize];
          MPI_Recv(ask, kAskSize, MPI_DOUBLE, st.MPI_SOURCE, kTagAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          if (ask[4] != 0.0 && g_stop_signal == 0) g_stop_signal = static_cast<int>(ask[4]);
          const int from = st.MPI_SOURCE;
          if (ask[0] >= 0.0) {
            remote.erase(from);
            Attempt a;
            a.exit_status = static_cast<int>(ask[1]);
            a.signal = static_cast<int>(ask[2]);
            a.wall = ask[3];
            if (g_stop_signal != 0 && classify(a) == Outcome::died)
              ++interrupted;  // stopped with the sweep: resumed by a rerun, not retried now
            else
              sweep->ended(static_cast<std::size_t>(ask[0]), a, " (rank " + std::to_string(from) + ")");
          }
          int job[3] = {kWait, 0, 0};
          if (g_stop_signal != 0) {  // this rank or another was signalled
            job[0] = kStop;
            --workers_left;
          } else if (sweep->has_pending()) {
            const auto n = sweep->next();
            job[0] = static_cast<int>(n.job);
            job[1] = n.resume ? 1 : 0;
            job[2] = n.attempt;
            remote[from] = n.job;
          } else if (local.empty() && remote.empty()) {
            job[0] = kStop;
            --workers_left;
          }
          MPI_Send(job, 3, MPI_INT, from, kTagJob, MPI_COMM_WORLD);
          if (job[0] >= 0) {
            const std::string& n = sweep->name(static_cast<std::size_t>(job[0]));
            if (n.size() >= static_cast<std::size_t>(kMaxName)) throw std::runtime_error("run name too long: " + n);
            MPI_Send(n.c_str(), static_cast<int>(n.size()) + 1, MPI_CHAR, from, kTagName, MPI_COMM_WORLD);
          }
          busy = true;
        }
      }
#endif
      if ((stopping || !sweep->has_pending()) && local.empty() && (stopping || remote.empty()) && workers_left == 0) break;
      if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (const std::exception& e) {
    // The other ranks wait for rank 0's answers: without MPI_Abort they would wait for ever.
    mpi.abort_on(e);
    throw;
  }
  if (stopping) {
    sweep->write_table();
    const std::string line = fmt::format(
        "mdem sweep: stopped ({}); {} run(s) interrupted, their checkpoints kept: run the same command again to resume "
        "them; {}",
        ::strsignal(g_stop_signal), interrupted, sweep->totals());
    std::cerr << line << "\n";
    if (log) log->line(line);
    return 3;
  }
  std::cout << "mdem sweep: " << sweep->totals() << "\n  wrote " << (dir / "sweep.h5").string() << ", "
            << (dir / "sweep.csv").string() << "\n";
  return sweep->all_done() ? 0 : 1;
}

}  // namespace mdem::app
