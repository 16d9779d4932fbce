// A ground motion sampled at a fixed step: records/ makes it (prepare_support_motion:
// resample, baseline-correct, integrate), the solver reads it (Loads::ground). One type,
// header-only, so that neither library links the other.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace mdem {

struct GroundState {
  double acc = 0;   // [m/s²]
  double vel = 0;   // [m/s]
  double disp = 0;  // [m]
};

// Samples at t_k = k·dt from t = 0, the solver's clock; vel and disp are the exact
// integrals of the piecewise-linear acc, starting from rest, so the three agree.
// Between samples a is linear, v quadratic and u cubic — the same exact integrals — so
// supports driven by u(t) at any Δt feel the record's acceleration, not a jolt at every
// sample (which linear interpolation of u would give: v piecewise constant).
struct SampledMotion {
  double dt = 0.0;  // [s]
  std::vector<double> acc, vel, disp;

  bool empty() const { return acc.empty(); }
  double end_time() const { return acc.empty() ? 0.0 : dt * double(acc.size() - 1); }

  // What the solver reads. Before t = 0 everything is 0; the last sample, at end_time(), is
  // acc.back(); after it a = 0, v and u hold their last values.
  double acc_at(double t) const {
    const Interval i = interval(t);
    if (!i.inside) return 0.0;
    return acc[i.k] + i.slope * i.s;
  }
  double vel_at(double t) const {
    const Interval i = interval(t);
    if (!i.inside) return i.before ? 0.0 : vel.back();
    return vel[i.k] + acc[i.k] * i.s + 0.5 * i.slope * i.s * i.s;
  }
  double disp_at(double t) const {
    const Interval i = interval(t);
    if (!i.inside) return i.before ? 0.0 : disp.back();
    return disp[i.k] + vel[i.k] * i.s + 0.5 * acc[i.k] * i.s * i.s + i.slope * i.s * i.s * i.s / 6.0;
  }

  // All three at once, as records/ documents them: the same values inside the record;
  // after the end disp moves on with the last velocity (0 after baseline correction).
  GroundState at(double t) const {
    const Interval i = interval(t);
    if (!i.inside && !i.before) return {0.0, vel.back(), disp.back() + vel.back() * (t - end_time())};
    return {acc_at(t), vel_at(t), disp_at(t)};
  }

 private:
  struct Interval {
    bool inside = false, before = true;
    std::size_t k = 0;
    double s = 0.0, slope = 0.0;  // time since sample k [s], da/dt in the interval [m/s³]
  };
  Interval interval(double t) const {
    Interval i;
    if (acc.empty() || dt <= 0.0 || t < 0.0) return i;
    i.before = false;
    const double last = static_cast<double>(acc.size() - 1);
    const double s = t / dt;
    // The last sample belongs to the record (docs/records.md): t = end_time(), up to the
    // round-off of computing it another way (1e-12 of a step), reads acc.back(), not the
    // after-end 0. It is evaluated in the last interval, where s may reach dt.
    if (s > last + 1e-12 * (1.0 + last)) return i;
    i.inside = true;
    if (acc.size() == 1) return i;  // a single sample at t = 0: no interval, slope 0
    const auto k = std::min(static_cast<std::size_t>(s), acc.size() - 2);
    i.k = k;
    i.s = t - static_cast<double>(k) * dt;
    i.slope = (acc[k + 1] - acc[k]) / dt;
    return i;
  }
};

}  // namespace mdem
