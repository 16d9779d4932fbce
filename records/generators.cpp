// Sine trains and impulses sampled onto a TimeSeries.
#include "records/generators.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "records/checks.hpp"

namespace mdem::records {
namespace {

// Number of steps covering length with a step no longer than dt. The 1e-9 slack keeps
// 1.0/0.01 at 100 steps rather than 101 from round-off.
// A generated motion of more than kMaxSamples samples (400 MB) is refused, not attempted.
constexpr double kMaxSamples = 5e7;
std::size_t steps_for(double length, double dt) {
  const double steps = std::ceil(length / dt - 1e-9);
  if (!(steps <= kMaxSamples))
    throw InputError("ground motion: " + std::to_string(length) + " s sampled every " + std::to_string(dt) +
                     " s would take more than 5e7 samples; shorten it or sample it more coarsely");
  return std::max<std::size_t>(1, static_cast<std::size_t>(steps));
}

}  // namespace

TimeSeries make_sine(const SineSpec& s) {
  require_finite(s.amplitude, "sine.amplitude");
  require_positive(s.period, "sine.period");
  require_non_negative(s.cycles, "sine.cycles");
  require_non_negative(s.duration, "sine.duration");
  require_non_negative(s.ramp_time, "sine.ramp_time");
  require_non_negative(s.ramp_cycles, "sine.ramp_cycles");
  require_non_negative(s.dt, "sine.dt");
  require_finite(s.phase, "sine.phase");
  require_finite(s.t0, "sine.t0");
  if ((s.cycles > 0) == (s.duration > 0))
    throw InputError("sine: expected exactly one of cycles and duration, got " +
                     std::string(s.cycles > 0 ? "both" : "neither"));
  if (s.ramp_time > 0 && s.ramp_cycles > 0)
    throw InputError("sine: expected at most one of ramp_time and ramp_cycles, got both");

  const double length = s.cycles > 0 ? s.cycles * s.period : s.duration;
  const double ramp = s.ramp_cycles > 0 ? s.ramp_cycles * s.period : s.ramp_time;
  const std::size_t n = steps_for(length, s.dt > 0 ? s.dt : s.period / 200);
  const double omega = 2 * std::numbers::pi / s.period;

  TimeSeries ts;
  ts.t0 = s.t0;
  ts.dt = length / double(n);
  ts.values.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = ts.dt * double(k);
    const double r = ramp > 0 ? std::min(1.0, t / ramp) : 1.0;
    ts.values[k] = s.amplitude * r * std::sin(omega * t + s.phase);
  }
  return ts;
}

TimeSeries make_impulse(const ImpulseSpec& s) {
  require_finite(s.amplitude, "impulse.amplitude");
  require_positive(s.duration, "impulse.duration");
  require_finite(s.start, "impulse.start");
  require_non_negative(s.dt, "impulse.dt");
  std::size_t n = steps_for(s.duration, s.dt > 0 ? s.dt : s.duration / 100);
  if (s.shape == ImpulseShape::triangular && n % 2 == 1) ++n;  // keep the apex on a sample

  TimeSeries ts;
  ts.t0 = s.start;
  ts.dt = s.duration / double(n);
  ts.values.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double x = double(k) / double(n);  // 0 … 1 across the pulse
    double shape = 1.0;
    switch (s.shape) {
      case ImpulseShape::rectangular: shape = 1.0; break;
      case ImpulseShape::half_sine: shape = std::sin(std::numbers::pi * x); break;
      case ImpulseShape::triangular: shape = 1.0 - std::abs(2.0 * x - 1.0); break;
    }
    ts.values[k] = s.amplitude * shape;
  }
  return ts;
}

}  // namespace mdem::records
