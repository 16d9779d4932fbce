// `mdem run` (see run_command.hpp).
#include "app/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "app/input_ranges.hpp"
#include "app/output_path.hpp"
#include "app/progress.hpp"
#include "app/scenario.hpp"
#include "app/units.hpp"
#include "mdem/input_error.hpp"
#include "solver/run.hpp"
#include "solver/threads.hpp"

namespace mdem::app {
namespace {

std::atomic<bool> g_stop{false};

// First SIGINT/SIGTERM: finish the step, write a checkpoint, close the file. A second SIGINT
// (Ctrl-C twice) gets the default action (the last periodic checkpoint still resumes). SIGTERM
// stays handled: it may come twice within milliseconds (a batch scheduler signals every process
// of a job, and `mdem sweep` passes its own on to its runs), and the second must not cost the
// checkpoint. Only async-signal-safe calls.
extern "C" void on_signal(int sig) {
  const bool again = g_stop.exchange(true);
  if (sig == SIGINT) std::signal(SIGINT, SIG_DFL);
  if (again) return;
  static const char msg[] = "\nmdem: stopping: writing a checkpoint and closing the output (Ctrl-C again to quit at once)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
}

}  // namespace

int parse_threads(const std::string& text) {
  if (text == "auto") return -1;
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 1 || n > 1024)
    throw InputError("--threads: expected auto or a whole number from 1 to 1024, got \"" + text + "\"");
  return static_cast<int>(n);
}

void parse_checkpoint_every(const std::string& text, int64_t* steps, double* seconds) {
  *steps = 0;
  *seconds = 0.0;
  const auto bad = [&]() {
    return InputError("--checkpoint-every: expected a number of steps (20000) or a wall time (30s, 10min, 1h), "
                      "or off; got \"" + text + "\"");
  };
  if (text == "off" || text == "never") return;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    throw bad();
  }
  std::string unit = text.substr(used);
  while (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
  if (!std::isfinite(value) || value < 0.0) throw bad();
  // A checkpoint copies the whole state: more often than kMinCheckpointSteps steps or
  // kMinCheckpointSeconds of wall time, the run would do little else (0 is "off").
  const auto too_often = [&]() {
    return InputError("--checkpoint-every: expected at least " + std::to_string(kMinCheckpointSteps) + " steps or " +
                      std::to_string(static_cast<int>(kMinCheckpointSeconds)) +
                      " s (a checkpoint copies the whole state), or off; got \"" + text + "\"");
  };
  if (unit.empty() || unit == "steps" || unit == "step") {
    if (value != std::floor(value) || value > 1e15) throw bad();
    if (value > 0.0 && value < static_cast<double>(kMinCheckpointSteps)) throw too_often();
    *steps = static_cast<int64_t>(value);
    return;
  }
  double wall = 0.0;
  try {
    wall = wall_seconds(text);
  } catch (const UnitError&) {
    throw bad();
  }
  if (wall > 0.0 && wall < kMinCheckpointSeconds) throw too_often();
  *seconds = wall;
}

static void check_counts(const Scenario& sc, const solver::Simulation& sim, bool duration_from_cli,
                  std::vector<std::string>* warnings) {
  const double dt = sim.dt(), duration = sim.model().settings.duration;
  const double steps = duration / dt;
  if (!std::isfinite(dt) || dt <= 0.0) throw InputError("mdem run: the time step is not a positive number (" +
                                                        std::to_string(dt) + " s); check the materials' stiffness and density");
  char buf[320];
  if (!std::isfinite(steps) || steps > kMaxSteps) {
    // The key to blame: a Δt given in the file, else the duration (the CLI's or the file's).
    std::snprintf(buf, sizeof buf,
                  "expected at most %.0e steps, got %.3g s / dt %.3g s (%s) = %.3g steps; shorten the duration%s",
                  kMaxSteps, duration, dt, sim.time_step().criterion.c_str(), steps,
                  sc.dt_at.empty() ? ", or check the materials' density and stiffness (they set dt)" : ", or raise dt");
    if (duration_from_cli) throw InputError(std::string("--duration: ") + buf);
    throw InputError((sc.dt_at.empty() ? sc.duration_at : sc.dt_at) + buf);
  }
  const double every = std::max(1.0, std::round(std::min(sc.frames_every, duration) / dt));
  const double frames = steps / every;
  const std::string frames_at = sc.frames_every_at.empty() ? "output.frames_every (default): " : sc.frames_every_at;
  if (frames > kMaxFrames) {
    std::snprintf(buf, sizeof buf, "expected at most %.0e frames in a run, got %.3g (one every %.0f steps of %.3g s); "
                  "write frames less often", kMaxFrames, frames, every, dt);
    throw InputError(frames_at + buf);
  }
  const double rows = steps / std::max(1.0, std::round(std::min(sc.series_every, duration) / dt));
  if (rows > kMaxSeriesRows) {
    std::snprintf(buf, sizeof buf, "expected at most %.0e rows of time series in a run, got %.3g; sample the series "
                  "less often", kMaxSeriesRows, rows);
    throw InputError((sc.series_every_at.empty() ? std::string("output.series_every (default): ") : sc.series_every_at) + buf);
  }
  // A load whose shortest time spans fewer than kMinStepsPerLoadTime steps is not represented:
  // a sine of 1e-300 s, or an impulse shorter than a few steps, shakes nothing.
  if (const LoadTime& lt = sc.shortest_load; lt.seconds > 0.0 && lt.seconds < ranges::kMinStepsPerLoadTime * dt) {
    std::snprintf(buf, sizeof buf,
                  "expected %s of at least %.0f time steps, %.3g s (dt = %.3g s, %s), got %.3g s; the run cannot "
                  "represent a shorter one",
                  lt.what.c_str(), ranges::kMinStepsPerLoadTime, ranges::kMinStepsPerLoadTime * dt, dt,
                  sim.time_step().criterion.c_str(), lt.seconds);
    throw InputError(lt.at + buf);
  }
  if (sc.frames_every < dt) {
    std::snprintf(buf, sizeof buf, "%.3g s is shorter than dt = %.3g s: a frame is written every step (%.3g frames)",
                  sc.frames_every, dt, frames);
    warnings->push_back(frames_at + buf);
  }
}

namespace {

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S%z", std::localtime(&t));
  return buf;
}

int run_command_logged(const RunArgs& args, RunLog& log);

}  // namespace

// NAME.log beside the output: the command, the version, everything the run prints, a progress
// line every --progress-every and the exit status. A run refused for bad input writes none.
int run_command(const RunArgs& args) {
  RunLog log;
  log.line("mdem " + std::string(MDEM_VERSION) + ", started " + now_text());
  if (!args.command_line.empty()) log.line("command: " + args.command_line);
  const int status = run_command_logged(args, log);
  log.line("exit status " + std::to_string(status) + " at " + now_text());
  return status;
}

namespace {

int run_command_logged(const RunArgs& args, RunLog& log) {
  const double progress_every = parse_progress_every(args.progress_every);
  int64_t checkpoint_steps = 0;
  double checkpoint_seconds = 0.0;
  parse_checkpoint_every(args.checkpoint_every, &checkpoint_steps, &checkpoint_seconds);
  const bool resume = !args.resume.empty();
  if (!resume && args.scenario.empty()) throw InputError("mdem run: give a scenario.yaml, or --resume run.h5");
  if (resume && args.duration > 0.0)
    throw InputError("--duration: a resumed run keeps the end time it started with");

  // The output first, before the scenario is read (it may calibrate a mix for minutes). The
  // lock keeps a second run off this output until this one ends; it is checked again once held,
  // since a run that ended just before may have left its result.
  const std::string output = resume ? args.resume : args.output;
  const std::string companion = std::filesystem::path(output).replace_extension(".xdmf").string();
  const std::vector<std::string> inputs = resume ? std::vector<std::string>{} : std::vector<std::string>{args.scenario};
  const auto check_paths = [&]() {
    if (resume) return;  // the run's own file, replaced by design
    check_output("-o", output, OutputKind::run, inputs, args.force);
    check_output("-o", companion, OutputKind::xdmf, inputs, args.force);
  };
  check_paths();
  const OutputLock lock(output + ".lock", output, "run");
  check_paths();

  ScenarioOptions load;
  load.allow_uncalibrated = args.allow_uncalibrated;
  load.cache_dir = args.cache_dir;
  const solver::UsableCores cores = solver::usable_cores();
  load.calibration_threads = args.threads > 0 ? args.threads : cores.count;
  load.note = [](const std::string& s) { std::cerr << "mdem run: " << s << "\n"; };
  Scenario sc;
  solver::ResumePoint from;
  std::string scenario_path;
  if (resume) {
    from = solver::find_resume_point(args.resume);
    for (const auto& note : from.notes) std::cerr << "note: " << note << "\n";
    // Relative paths in the scenario (materials, records) resolve against its original folder.
    scenario_path = from.scenario_path;
    // The run was accepted when it started (its warnings are in its file): no packing check again.
    load.allow_uncalibrated = true;
    sc = load_scenario_text(from.scenario, scenario_path.empty() ? args.resume : scenario_path, load);
    sc.model.settings.duration = from.end_time;
    sc.model.settings.threads = std::max(0, args.threads);  // not given: auto, whatever the run used before
  } else {
    sc = load_scenario(args.scenario, load);
    scenario_path = std::filesystem::absolute(args.scenario).lexically_normal().string();
    if (args.threads != 0) sc.model.settings.threads = std::max(0, args.threads);
    if (args.duration > 0.0) sc.model.settings.duration = args.duration;
  }
  for (const auto& w : sc.warnings) std::cerr << "warning: " << w << "\n";

  // 0 after the above: auto, the usable cores, and the governor may use fewer while running.
  const bool auto_threads = sc.model.settings.threads == 0;
  if (auto_threads) sc.model.settings.threads = cores.count;
  solver::Simulation sim(std::move(sc.model));
  const auto& m = sim.model();
  std::vector<std::string> count_warnings;
  check_counts(sc, sim, !resume && args.duration > 0.0, &count_warnings);
  for (const auto& w : count_warnings) std::cerr << "warning: " << w << "\n";
  solver::RunOptions opt;
  opt.output = output;
  // A cadence longer than the run means the same as the run's length (frames at start and end
  // only), and keeps steps-per-frame within integers.
  opt.frames_every = std::min(sc.frames_every, m.settings.duration);
  opt.series_every = std::min(sc.series_every, m.settings.duration);
  opt.checkpoint_steps = checkpoint_steps;
  opt.checkpoint_seconds = checkpoint_seconds;
  opt.scenario_path = scenario_path;
  if (resume) opt.resume_from = from.source;
  opt.warnings = sc.warnings;  // a resumed run keeps those its file has
  opt.facts = sc.facts;
  opt.division_materials = sc.material_names;
  opt.division_properties = sc.material_properties;
  // Any count above 1 is the most the run uses: with a core taken by another process, fewer
  // threads can step many times faster (docs/performance.md, "Threads"), and the count changes
  // no result. --fixed-threads keeps it.
  if (!args.fixed_threads && m.settings.threads > 1) {
    opt.adapt_threads = m.settings.threads;
    opt.thread_change = [](const std::string& line) { std::cerr << "mdem run: " << line << "\n"; };
  }
  for (const auto& w : solver::check_output(sim, opt)) std::cerr << "warning: " << w << "\n";
  {
    const std::string log_path = std::filesystem::path(output).replace_extension(".log").string();
    std::error_code ec;
    const auto st = std::filesystem::symlink_status(log_path, ec);
    const bool other_kind = !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st);
    if (other_kind || !log.open(log_path, resume))
      std::cerr << "warning: " << log_path << ": " << (other_kind ? "not a regular file" : "cannot be written")
                << "; the run keeps no log\n";
  }

  std::cout << "mdem run: " << m.name << "\n";
  if (resume)
    std::cout << "  resuming from " << from.source << " at step " << from.steps << " (t = " << from.time << " s)\n";
  std::cout << "  " << sim.discs().size() << " discs, " << sim.bonds().size() << " pore-springs, "
            << m.assembly.division_names.size() << " divisions; load: " << (sc.record.empty() ? "gravity" : sc.record)
            << "\n";
  for (const auto& f : sc.facts) std::cout << "  " << f << "\n";
  std::cout
            << "  dt = " << sim.dt() << " s (" << sim.time_step().criterion << "), "
            << static_cast<long long>(std::ceil(m.settings.duration / sim.dt() - 1e-9)) << " steps to "
            << m.settings.duration << " s on " << m.settings.threads << " thread(s)"
            << (auto_threads ? " (auto: " + cores.basis + (opt.adapt_threads > 1 ? "; adapted while running)" : ")")
                : opt.adapt_threads > 1 ? " (at most " + std::to_string(opt.adapt_threads) + "; adapted while running)"
                                        : std::string())
            << "\n"
            << std::flush;

  const bool show = progress_wanted(args.quiet);
  const bool batch = !args.quiet && !show;  // stderr is a file or a pipe: full lines, every progress_every
  auto last_line = std::chrono::steady_clock::now();
  opt.progress = [&](const solver::Progress& p) {
    if (show) print_progress(p);
    const auto now = std::chrono::steady_clock::now();
    if (progress_every <= 0.0 || std::chrono::duration<double>(now - last_line).count() < progress_every) return;
    last_line = now;
    if (batch) std::cerr << "  " << progress_line(p) << std::endl;
    else log.line(progress_line(p));
  };
  g_stop = false;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  opt.stop = &g_stop;
  const solver::RunOutcome out = solver::run(sim, opt);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (show) end_progress_line();
  for (const auto& w : out.warnings) std::cerr << "warning: " << w << "\n";

  const double n = static_cast<double>(sim.discs().size());
  const double rate = out.step_loop_seconds > 0 ? n * static_cast<double>(out.steps) / out.step_loop_seconds : 0.0;
  std::cout << "  " << out.status << " after " << out.steps << " steps; " << sim.cracks().size() << " cracks\n"
            << "  step loop " << out.step_loop_seconds << " s: " << rate / 1e6 << " M particle-steps/s, "
            << rate * sim.mean_interactions() / n / 1e6 << " M interaction-steps/s\n";
  if (opt.adapt_threads > 1) std::cout << "  threads: " << out.thread_history << "\n";
  if (!sim.lost_discs().empty()) {
    const solver::LostDisc& first = sim.lost_discs().front();
    std::cout << "  " << sim.lost_discs().size() << " disc(s) fell or were flung off the model (left its bounds) and were "
              << "frozen where found, the first at t = " << first.time << " s (/meta/lost_discs in run.h5)\n";
  }
  if (out.output_failed) {
    std::cerr << "mdem: " << out.status << "\n  " << out.written << " is incomplete and may be damaged.\n";
    if (out.resumable)
      std::cerr << "  Free some space (or fix the disk), then continue from the last checkpoint:\n"
                << "    mdem run --resume " << output << "\n";
    else
      std::cerr << "  No checkpoint was written yet; fix the disk and start the run again.\n";
    return 5;
  }
  std::cout << "  wrote " << output << (out.complete ? "" : " (marked incomplete)") << "\n";
  if (out.status.rfind("unstable", 0) == 0) {
    std::cerr << "mdem: " << out.status << "\n";
    return 4;
  }
  if (!out.complete) {
    std::cout << "  the state at step " << out.steps << " is saved in " << output << "; continue with:\n"
              << "    mdem run --resume " << output << "\n";
    return 3;
  }
  return 0;
}

}  // namespace

}  // namespace mdem::app
