// A uniformly sampled signal with an explicit policy for times outside the samples.
#pragma once
#include <cstddef>
#include <vector>

namespace mdem::records {

// Samples values[k] at t0 + k·dt, SI units of whatever the signal is (m/s², m/s, m).
// Between samples at() interpolates linearly: that piecewise-linear function *is* the
// signal, and the integrators and the spectrum solve it exactly.
struct TimeSeries {
  // What the signal is outside [t0, end_time()] (OpenSees' `-useLast`, made explicit):
  //   zero:      0 before t0 and after the end (accelerations: the ground is at rest);
  //   hold_last: values.front() before t0, values.back() after the end (integrals:
  //              the ground stays where the record left it).
  enum class AfterEnd { zero, hold_last };

  double t0 = 0;  // time of values[0] [s]
  double dt = 0;  // sampling step [s], > 0 whenever there are 2 or more values
  std::vector<double> values;
  AfterEnd after_end = AfterEnd::zero;

  double at(double t) const;
  double end_time() const { return values.empty() ? t0 : t0 + dt * double(values.size() - 1); }
  std::size_t size() const { return values.size(); }
};

}  // namespace mdem::records
