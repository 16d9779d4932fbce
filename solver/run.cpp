// The run loop: steps, output at the chosen cadence, progress, checkpoints, interruption,
// the energy watchdog, and what happens when the output cannot be written (docs/robustness.md).
#include "solver/run.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <optional>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "mdem/input_error.hpp"
#include "solver/checkpoint.hpp"
#include "solver/run_writer.hpp"
#include "solver/threads.hpp"

namespace mdem::solver {

namespace {

// Kinetic energy cannot exceed the energy the model started with plus the work its loads have
// done since (gravity: the drop of the free mass; moving supports: −f·v summed every step; body
// load: trapezoidal over the series samples). Damping, cracks and slip only take energy out.
// Design note: the factor 10 and the floor (all free mass at 1 mm/s) absorb the sampling error
// of the body-load work and the bounded energy error of velocity Verlet, so a run that obeys
// physics never trips it, while an unstable one, whose energy grows exponentially, does within
// a few e-foldings — often before any disc moves a quarter radius in a step.
class EnergyWatch {
 public:
  static constexpr double kFactor = 10.0;

  explicit EnergyWatch(const Simulation& sim) {
    const Model& model = sim.model();
    const Discs& d = sim.discs();
    const auto& names = model.assembly.support_names;
    const GroundMotion& gm = model.loads.ground;
    std::vector<bool> moves(names.size() + 1, false);
    for (std::size_t g = 1; g <= names.size(); ++g) {
      SupportMotion::Kind kind = names[g - 1] == "ground" ? SupportMotion::Kind::ground : SupportMotion::Kind::fixed;
      if (g <= model.loads.supports.size()) kind = model.loads.supports[g - 1].kind;
      moves[g] = kind == SupportMotion::Kind::constant_velocity ||
                 (kind == SupportMotion::Kind::ground && gm.apply == MotionApply::support);
    }
    double free_mass = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      const auto g = static_cast<std::size_t>(d.support[k]);
      if (g == 0) free_mass += d.mass[k];
      else if (g < moves.size() && moves[g]) moving_.push_back(static_cast<int32_t>(k));
    }
    floor_ = 0.5 * free_mass * 1e-6;
    gravity_ = model.loads.gravity;
    body_ = gm.apply == MotionApply::body || model.loads.actuator.division >= 0;
  }

  void start(const Simulation& sim, const Observables& o, EnergyAccount& acc) const {
    acc = {};
    acc.initial = o.kinetic_energy + o.strain_energy;
    acc.body_power = body_power(sim);
    acc.last_time = sim.time();
  }

  void after_step(const Simulation& sim, EnergyAccount& acc) const {
    if (moving_.empty()) return;
    const Discs& d = sim.discs();
    double p = 0.0;
    for (int32_t k : moving_) p -= d.fx[k] * d.kin[k].vx + d.fz[k] * d.kin[k].vz;
    acc.support_work += p * sim.dt();
  }

  // At a series sample: books the body-load work, then returns "" or why the run is unstable.
  std::string check(const Simulation& sim, const Observables& o, EnergyAccount& acc) const {
    const Discs& d = sim.discs();
    if (body_) {
      const double p = body_power(sim);
      acc.body_work += 0.5 * (p + acc.body_power) * (sim.time() - acc.last_time);
      acc.body_power = p;
    }
    acc.last_time = sim.time();
    double drop = 0.0;
    if (gravity_ != 0.0) {
      double height = 0.0;
      for (std::size_t k = 0; k < d.size(); ++k)
        if (d.support[k] == 0) height += d.mass[k] * d.kin[k].z;
      drop = sim.initial_mass_height() - height;
    }
    const double available = acc.initial + acc.support_work + acc.body_work + gravity_ * drop;
    const bool runaway = !std::isfinite(o.kinetic_energy) ||
                         (std::isfinite(available) && o.kinetic_energy > kFactor * std::max(available, 0.0) + floor_);
    if (!runaway) return {};
    // The fastest free disc is where it shows first.
    std::size_t worst = 0;
    double vmax = -1.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      if (d.support[k] != 0) continue;
      const double v = std::hypot(d.kin[k].vx, d.kin[k].vz);
      if (!(v <= vmax)) { vmax = v; worst = k; }
    }
    std::ostringstream msg;
    msg << "unstable at step " << sim.steps() << " (t = " << sim.time() << " s): disc " << worst << " at ("
        << d.kin[worst].x << ", " << d.kin[worst].z << ") m moves fastest (" << vmax << " m/s); kinetic energy "
        << o.kinetic_energy << " J exceeds " << kFactor << "x what the start and the loads can supply ("
        << available << " J), so the scheme is creating energy: dt = " << sim.dt() << " s ("
        << sim.time_step().criterion
        << ") is too large for the stiffness, or a stiffness or mass is wrong: lower time_step.factor, check the "
           "spring constants, masses and the load";
    return msg.str();
  }

 private:
  double body_power(const Simulation& sim) const {
    if (!body_) return 0.0;
    const Model& model = sim.model();
    const double actuator = sim.actuator_power();
    if (model.loads.ground.apply != MotionApply::body) return actuator;
    const Discs& d = sim.discs();
    const double t = sim.time();
    const double ax = model.loads.ground.x.empty() ? 0.0 : -model.loads.ground.x.acc_at(t);
    const double az = model.loads.ground.z.empty() ? 0.0 : -model.loads.ground.z.acc_at(t);
    double px = 0.0, pz = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k)
      if (d.support[k] == 0) { px += d.mass[k] * d.kin[k].vx; pz += d.mass[k] * d.kin[k].vz; }
    return ax * px + az * pz + actuator;
  }

  std::vector<int32_t> moving_;
  double floor_ = 0.0, gravity_ = 0.0;
  bool body_ = false;
};

int64_t total_steps(const Simulation& sim) {
  return static_cast<int64_t>(std::ceil(sim.model().settings.duration / sim.dt() - 1e-9));
}

std::string megabytes(double bytes) {
  std::ostringstream s;
  s.precision(bytes < 1e7 ? 2 : 0);
  s << std::fixed << bytes / 1e6 << " MB";
  return s.str();
}

}  // namespace

RunOutcome run(Simulation& sim, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const double dt = sim.dt();
  const double end = sim.model().settings.duration;
  LoopState loop;
  const EnergyWatch watch(sim);
  std::unique_ptr<RunWriter> writer;
  if (opt.resume_from.empty()) {
    loop.total_steps = total_steps(sim);
    // Cadences in whole steps, so the output times do not depend on round-off.
    loop.frame_every = std::max<int64_t>(1, static_cast<int64_t>(std::llround(opt.frames_every / dt)));
    loop.series_every = std::max<int64_t>(1, static_cast<int64_t>(std::llround(opt.series_every / dt)));
    writer = std::make_unique<RunWriter>(opt.output, sim, opt.scenario_path, opt.facts, opt.warnings);
    writer->materials(opt.division_materials, opt.division_properties);
    const Observables o = sim.observe();
    watch.start(sim, o, loop.energy);
    writer->write_series(sim, o);
    writer->write_frame(sim);
  } else {
    try {
      writer = std::make_unique<RunWriter>(opt.output, sim, opt.resume_from, &loop);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(opt.resume_from + ": cannot resume: " + e.what());
    }
    if (loop.total_steps != total_steps(sim))
      throw InputError(opt.resume_from + ": the end time differs from the checkpointed run's (" +
                       std::to_string(loop.total_steps) + " steps)");
  }
  const int64_t total = loop.total_steps;
  const int64_t frame_every = loop.frame_every, series_every = loop.series_every;
  const double earlier_seconds = loop.step_loop_seconds;

  RunOutcome out;
  std::optional<ThreadGovernor> governor;
  if (opt.adapt_threads > 1) governor.emplace(opt.adapt_threads, sim.threads());
  double loop_seconds = 0.0;
  const auto started = clock::now();
  auto last_report = started, last_checkpoint = started;
  bool stable = true, stopped = false;
  std::string energy_problem;
  try {
    while (sim.steps() < total) {
      if ((opt.stop && opt.stop->load()) || (opt.stop_at_step > 0 && sim.steps() >= opt.stop_at_step)) {
        stopped = true;
        break;
      }
      // Step until the next output or checkpoint, timing only the step loop (step_loop_seconds in /meta).
      int64_t next = std::min({total, (sim.steps() / series_every + 1) * series_every,
                               (sim.steps() / frame_every + 1) * frame_every});
      if (opt.checkpoint_steps > 0) next = std::min(next, (sim.steps() / opt.checkpoint_steps + 1) * opt.checkpoint_steps);
      if (opt.stop_at_step > sim.steps()) next = std::min(next, opt.stop_at_step);
      const auto t0 = clock::now();
      const int64_t first = sim.steps();
      while (sim.steps() < next && (stable = sim.step())) watch.after_step(sim, loop.energy);
      const double stretch = std::chrono::duration<double>(clock::now() - t0).count();
      loop_seconds += stretch;
      if (governor) {
        if (const auto n = governor->report(sim.steps(), sim.steps() - first, stretch)) {
          sim.set_threads(*n);
          if (opt.thread_change) {
            const ThreadGovernor::Change& c = governor->changes().back();
            char line[160];
            std::snprintf(line, sizeof line, "threads: %d -> %d at t = %.4g s (%.3g steps/s on %d)", c.from, c.to,
                          sim.time(), c.rate_from, c.from);
            opt.thread_change(line);
          }
        }
      }
      if (!stable) break;
      const int64_t s = sim.steps();
      if (s % series_every == 0 || s == total) {
        const Observables o = sim.observe();
        energy_problem = watch.check(sim, o, loop.energy);
        writer->write_series(sim, o);
        if (!energy_problem.empty()) {
          stable = false;
          break;
        }
      }
      if (s % frame_every == 0 || s == total) writer->write_frame(sim);
      loop.step_loop_seconds = earlier_seconds + loop_seconds;
      const auto now = clock::now();
      const bool due = (opt.checkpoint_steps > 0 && s % opt.checkpoint_steps == 0) ||
                       (opt.checkpoint_seconds > 0 &&
                        std::chrono::duration<double>(now - last_checkpoint).count() >= opt.checkpoint_seconds);
      if (due && s < total) {
        writer->checkpoint(sim, loop);
        ++out.checkpoints;
        last_checkpoint = clock::now();
      }
      if (opt.progress && std::chrono::duration<double>(now - last_report).count() > 0.5) {
        last_report = now;
        const double rate = static_cast<double>(s) / std::max(earlier_seconds + loop_seconds, 1e-9);
        opt.progress({s, total, sim.time(), end, rate, static_cast<int64_t>(sim.cracks().size())});
      }
    }
    out.steps = sim.steps();
    loop.step_loop_seconds = earlier_seconds + loop_seconds;
    out.step_loop_seconds = loop.step_loop_seconds;
    if (!stable) {
      out.status = "unstable: " + (energy_problem.empty() ? sim.instability() : energy_problem);
    } else if (stopped) {
      out.status = "interrupted";
      writer->checkpoint_in_place(sim, loop);  // before the diagnosis frame: resume cuts that off
      out.resumable = true;
    } else {
      out.status = "finished";
      out.complete = true;
    }
    if (!out.complete && writer->last_frame_step() != sim.steps()) writer->write_frame(sim);  // for diagnosis
    out.final_threads = sim.threads();
    out.thread_history = governor ? governor->history() : std::to_string(sim.threads()) + (sim.threads() == 1 ? " thread throughout" : " threads throughout");
    writer->meta("thread_history", out.thread_history);
    writer->finish(sim, out.status, out.complete, loop.step_loop_seconds);
    out.written = opt.output;
    out.warnings = writer->warnings();
  } catch (const std::runtime_error& e) {
    // Disk full or an I/O error: NAME.partial may be damaged, so it keeps its name; the last
    // checkpoint is left alone and still resumes.
    writer->abandon();
    out.steps = sim.steps();
    out.step_loop_seconds = earlier_seconds + loop_seconds;
    out.complete = false;
    out.output_failed = true;
    out.status = std::string("output failed: ") + e.what();
    out.written = opt.output + ".partial";
    out.resumable = false;
    try {
      find_resume_point(opt.output);
      out.resumable = true;
    } catch (const std::exception&) {
    }
  }
  return out;
}

std::vector<std::string> check_output(const Simulation& sim, const RunOptions& opt) {
  namespace fs = std::filesystem;
  std::vector<std::string> warnings;
  const std::string& path = opt.output;
  std::error_code ec;
  const fs::path folder = fs::absolute(path, ec).parent_path();
  if (!fs::is_directory(folder, ec)) throw InputError(path + ": output folder " + folder.string() + " does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder; give a file name such as " + path + "/run.h5");
  // (A resume may replace a damaged NAME: it continues from NAME.checkpoint.)
  if (opt.resume_from.empty() && fs::is_regular_file(path, ec) && fs::file_size(path, ec) > 0) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    char sig[8] = {};
    const bool hdf5 = fd >= 0 && ::read(fd, sig, 8) == 8 && std::string(sig, 8) == "\x89HDF\r\n\x1a\n";
    if (fd >= 0) ::close(fd);
    if (!hdf5)
      throw InputError(path + ": exists and is not an HDF5 file; not replacing it (a typo in -o?)");
  }
  // A run writing NAME.partial holds a lock on it (HDF5 file locking); never clobber it.
  const std::string partial = path + ".partial";
  if (fs::exists(partial, ec)) {
    const int fd = ::open(partial.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      const bool busy = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
      ::close(fd);
      if (busy) throw InputError(partial + ": another mdem run is writing it; choose another -o or stop that run");
    }
  }
  {
    std::string probe = (folder / ".mdem-probe-XXXXXX").string();
    const int fd = ::mkstemp(probe.data());
    if (fd < 0) throw InputError(path + ": cannot write in " + folder.string() + " (permissions?)");
    const bool wrote = ::write(fd, "mdem", 4) == 4;
    ::close(fd);
    ::unlink(probe.c_str());
    if (!wrote) throw InputError(path + ": cannot write in " + folder.string() + " (disk full?)");
  }
  if (opt.resume_from.empty() && fs::exists(path + ".checkpoint", ec))
    warnings.push_back(path + ".checkpoint of an earlier, unfinished run will be replaced; to continue that run "
                              "instead: mdem run --resume " + path);

  // Room: uncompressed sizes (compression only helps), the checkpoint copy included.
  const double n = static_cast<double>(sim.discs().size()), m = static_cast<double>(sim.bonds().size());
  const double verlet = static_cast<double>(sim.contacts().size());
  const auto touching = static_cast<double>(sim.touching_contacts());
  const double divisions = static_cast<double>(sim.model().assembly.division_names.size());
  const double fixed = n * 40.0 + m * 28.0 + 256e3;
  const double frame = n * 40.0 + m * 9.0 + std::max(touching, n) * 16.0 + 64.0;
  const double series_row = 96.0 + 16.0 * divisions;
  const double state = n * 100.0 + m * 12.0 + verlet * 16.0 + 64e3;  // the checkpoint (checkpoint.cpp)
  const double dt = sim.dt();
  const double steps = std::ceil(sim.model().settings.duration / dt);
  const double frames = steps / std::max(1.0, std::round(opt.frames_every / dt)) + 2.0;
  const double samples = steps / std::max(1.0, std::round(opt.series_every / dt)) + 2.0;
  const bool checkpoints = opt.checkpoint_steps > 0 || opt.checkpoint_seconds > 0;
  const double start = (fixed + 3.0 * frame) * (checkpoints ? 2.0 : 1.0) + state + 1e6;
  const double whole = (fixed + frames * frame + samples * series_row) * (checkpoints ? 2.0 : 1.0) + state;
  struct statvfs vfs {};
  if (::statvfs(folder.c_str(), &vfs) == 0) {
    const double free = static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize);
    if (free < start)
      throw InputError(path + ": only " + megabytes(free) + " free in " + folder.string() + "; the run needs at least " +
                       megabytes(start) + " to start (fixed datasets, first frames" +
                       (checkpoints ? ", a checkpoint)" : ")"));
    if (free < whole)
      warnings.push_back("the whole output may need up to " + megabytes(whole) +
                         " (uncompressed" + (checkpoints ? ", with the checkpoint copy" : "") + ") and only " +
                         megabytes(free) + " is free in " + folder.string() +
                         "; if the disk fills, the run stops and resumes from its last checkpoint");
  }
  return warnings;
}

}  // namespace mdem::solver
