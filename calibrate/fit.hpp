// The one place NLopt is used: a bounded, derivative-free minimisation fit(objective, bounds).
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace mdem::calibrate {

struct FitBounds {
  std::vector<double> lower, upper;
};

struct FitOptions {
  std::string algorithm = "LN_BOBYQA";  // any NLopt local derivative-free name: LN_BOBYQA, LN_SBPLX, LN_NELDERMEAD, LN_COBYLA
  int max_evaluations = 40;
  double initial_step = 0.0;            // per coordinate; 0: NLopt's default
  double x_tolerance = 1e-3;            // relative tolerance on x
  double f_target = -1e300;             // stop once the objective falls below (stopval)
};

struct FitResult {
  std::vector<double> x;
  double objective = 0.0;
  int evaluations = 0;
  std::string algorithm;
  std::string stop_reason;  // NLopt's result code, in words
};

// The objective may return a value and ask to stop (set *stop = true): the fit then ends with
// the best point so far. Evaluations are sequential (each one may be parallel inside).
using Objective = std::function<double(const std::vector<double>& x, bool* stop)>;

// Throws std::invalid_argument for an unknown algorithm name or inconsistent bounds.
FitResult fit(const Objective& objective, std::vector<double> start, const FitBounds& bounds, const FitOptions& options);

}  // namespace mdem::calibrate
