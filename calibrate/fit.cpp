// NLopt behind fit(): bounded derivative-free local minimisation (see fit.hpp).
#include "calibrate/fit.hpp"

#include <nlopt.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace mdem::calibrate {
namespace {

struct Context {
  const Objective* objective = nullptr;
  nlopt_opt opt = nullptr;
  int evaluations = 0;
  double best = std::numeric_limits<double>::max();
  std::vector<double> best_x;
};

double trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  (void)grad;  // derivative-free algorithms only
  std::vector<double> v(x, x + n);
  bool stop = false;
  const double f = (*c->objective)(v, &stop);
  ++c->evaluations;
  if (f < c->best) {
    c->best = f;
    c->best_x = v;
  }
  if (stop) nlopt_force_stop(c->opt);
  return f;
}

const char* reason(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "objective below target";
    case NLOPT_FTOL_REACHED: return "objective tolerance reached";
    case NLOPT_XTOL_REACHED: return "parameter tolerance reached";
    case NLOPT_MAXEVAL_REACHED: return "evaluation budget used";
    case NLOPT_MAXTIME_REACHED: return "time budget used";
    case NLOPT_FORCED_STOP: return "targets met";
    case NLOPT_ROUNDOFF_LIMITED: return "round-off limited";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    default: return "failure";
  }
}

}  // namespace

FitResult fit(const Objective& objective, std::vector<double> start, const FitBounds& bounds, const FitOptions& o) {
  const auto n = static_cast<unsigned>(start.size());
  if (bounds.lower.size() != n || bounds.upper.size() != n)
    throw std::invalid_argument("fit: bounds and start differ in size");
  for (unsigned k = 0; k < n; ++k) {
    if (!(bounds.lower[k] < bounds.upper[k])) throw std::invalid_argument("fit: lower bound not below upper bound");
    start[k] = std::clamp(start[k], bounds.lower[k], bounds.upper[k]);
  }
  // Held as int: the −1 of an unknown name is not a valid enumerator.
  const int code = static_cast<int>(nlopt_algorithm_from_string(o.algorithm.c_str()));
  if (code < 0) throw std::invalid_argument("fit: unknown NLopt algorithm " + o.algorithm);
  const auto algorithm = static_cast<nlopt_algorithm>(code);
  nlopt_opt opt = nlopt_create(algorithm, n);
  if (!opt) throw std::invalid_argument("fit: NLopt cannot create " + o.algorithm);
  Context c;
  c.objective = &objective;
  c.opt = opt;
  nlopt_set_lower_bounds(opt, bounds.lower.data());
  nlopt_set_upper_bounds(opt, bounds.upper.data());
  nlopt_set_min_objective(opt, trampoline, &c);
  nlopt_set_maxeval(opt, o.max_evaluations);
  nlopt_set_xtol_rel(opt, o.x_tolerance);
  if (o.f_target > -1e300) nlopt_set_stopval(opt, o.f_target);
  if (o.initial_step > 0.0) nlopt_set_initial_step1(opt, o.initial_step);
  double f = 0.0;
  std::vector<double> x = start;
  const nlopt_result r = nlopt_optimize(opt, x.data(), &f);
  nlopt_destroy(opt);
  FitResult res;
  res.algorithm = o.algorithm;
  res.evaluations = c.evaluations;
  res.stop_reason = reason(r);
  res.x = c.best_x.empty() ? x : c.best_x;
  res.objective = c.best_x.empty() ? f : c.best;
  return res;
}

}  // namespace mdem::calibrate
