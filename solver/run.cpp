// The run loop: steps, output at the chosen cadence, progress, interruption, watchdog.
#include "solver/run.hpp"

#include <chrono>
#include <cmath>

#include "solver/run_writer.hpp"

namespace mdem::solver {

RunOutcome run(Simulation& sim, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  RunWriter writer(opt.output, sim);
  const double dt = sim.dt();
  const double end = sim.model().settings.duration;
  const auto total = static_cast<int64_t>(std::ceil(end / dt - 1e-9));
  // Cadences in whole steps, so the output times do not depend on round-off.
  const int64_t frame_every = std::max<int64_t>(1, static_cast<int64_t>(std::llround(opt.frames_every / dt)));
  const int64_t series_every = std::max<int64_t>(1, static_cast<int64_t>(std::llround(opt.series_every / dt)));

  RunOutcome out;
  writer.write_series(sim);
  writer.write_frame(sim);
  double loop_seconds = 0.0;
  const auto started = clock::now();
  auto last_report = started;
  bool stable = true;
  while (sim.steps() < total) {
    if (opt.stop && opt.stop->load()) {
      out.status = "interrupted";
      break;
    }
    // Step until the next output, timing only the step loop (step_loop_seconds in /meta).
    const int64_t next = std::min({total, (sim.steps() / series_every + 1) * series_every,
                                   (sim.steps() / frame_every + 1) * frame_every});
    const auto t0 = clock::now();
    while (sim.steps() < next && (stable = sim.step())) {
    }
    loop_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    if (!stable) break;
    if (sim.steps() % series_every == 0 || sim.steps() == total) writer.write_series(sim);
    if (sim.steps() % frame_every == 0 || sim.steps() == total) writer.write_frame(sim);
    const auto now = clock::now();
    if (opt.progress && std::chrono::duration<double>(now - last_report).count() > 0.5) {
      last_report = now;
      const double rate = static_cast<double>(sim.steps()) / std::max(loop_seconds, 1e-9);
      opt.progress({sim.steps(), total, sim.time(), end, rate,
                    static_cast<int64_t>(sim.cracks().size())});
    }
  }
  out.steps = sim.steps();
  out.step_loop_seconds = loop_seconds;
  if (!stable) {
    out.status = "unstable: " + sim.instability();
  } else if (out.status.empty()) {
    out.status = "finished";
    out.complete = true;
  }
  if (!out.complete) writer.write_frame(sim);  // the state where it stopped, for diagnosis
  writer.finish(sim, out.status, out.complete, loop_seconds);
  return out;
}

}  // namespace mdem::solver
