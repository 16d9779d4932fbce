// Values of a sampled curve at other abscissae (GSL linear or natural cubic spline).
#pragma once
#include <span>
#include <vector>

namespace mdem::records {

enum class Interpolation {
  linear,        // keeps peaks no higher than the data, exact for the piecewise-linear signal
  cubic_spline,  // natural cubic spline: smoother, may overshoot between samples
};

// y(x) through the points (x[k], y[k]), x strictly increasing, evaluated at each of
// `at`; points outside [x.front(), x.back()] take the nearest end value.
std::vector<double> interpolate(std::span<const double> x, std::span<const double> y,
                                std::span<const double> at, Interpolation method);

}  // namespace mdem::records
