// Mix design → micro-parameters (see calibrate.hpp and docs/calibration.md).
//
// Design note: every response of the model is linear in the spring constants when the cohesion
// scales with them (C = κ·k_n,p·(β − 1)·d) and the test is quasi-static: multiplying all springs
// by s multiplies every stress by s and leaves every strain unchanged. So E is matched by one
// factor, not fitted, and the strength fit can compare f'c·(E_target/E_measured) with the
// target at each trial point. At a fixed κ both strengths also scale with β − 1, so f'c/f_t is
// a function of κ alone: NLopt searches one dimension, β − 1 and the scale follow by proportion.
#include "calibrate/calibrate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "calibrate/fit.hpp"
#include "calibrate/journal.hpp"

namespace mdem::calibrate {

const char* priority_name(Priority p) {
  switch (p) {
    case Priority::compressive: return "compressive";
    case Priority::tensile: return "tensile";
    default: return "both";
  }
}

double eurocode_tensile_strength(double fc) {
  const double fck_mpa = std::max(0.0, fc / 1e6 - 8.0);
  return 0.30 * std::pow(fck_mpa, 2.0 / 3.0) * 1e6;
}

double eurocode_strain_at_peak(double fc) {
  return std::min(2.8, 0.7 * std::pow(std::max(0.0, fc / 1e6), 0.31)) * 1e-3;
}

double fib_fracture_energy(double fc) { return 73.0 * std::pow(std::max(0.0, fc / 1e6), 0.18); }

Stats stats(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  if (v.size() > 1) {
    double q = 0.0;
    for (double x : v) q += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(q / static_cast<double>(v.size() - 1));
  }
  return s;
}

namespace {

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
std::string mpa(double pa) { return fmt("%.2f MPa", pa / 1e6); }
std::string gpa(double pa) { return fmt("%.2f GPa", pa / 1e9); }
std::string pct(double x) { return fmt("%+.1f%%", 100.0 * x); }

// Runs body(k) for k in [0, n) on `threads` threads; the first exception is rethrown after the
// loop (an exception must not leave an OpenMP region).
template <typename F>
void parallel_for(int64_t n, int threads, F&& body) {
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic) num_threads(std::max(1, threads))
  for (int64_t k = 0; k < n; ++k) {
    try {
      body(k);
    } catch (...) {
#pragma omp critical(mdem_calibrate_error)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

// The sheet (2D) values of the mix's targets: what a uniaxial virtual test should measure.
SheetElasticity target_sheet(const Mix& mix) { return to_sheet({mix.youngs_modulus, mix.poisson_ratio}, mix.plane); }

bool tension_only(const Mix& mix) { return !(mix.compressive_strength > 0.0); }

// One quasi-static test: the platens reach the peak after `transits` bar-wave transits; when the
// peak comes much earlier than expected, the test is repeated at a rate set by the peak it found.
LabResult quasi_static(const LabSpecimen& s, const solver::Material& m, LabTestKind kind, double expected_peak_strain,
                       double vbar, double transits, int* simulations, LabJournal* journal) {
  LabSettings ls;
  double expected = expected_peak_strain;
  LabResult r;
  for (int attempt = 0; attempt < 3; ++attempt) {
    ls.strain_rate = quasi_static_strain_rate(expected, s.height, vbar, transits);
    ls.max_strain = 10.0 * expected;
    ls.sample_strain = expected / 500.0;
    r = run_or_recall(journal, s, m, kind, ls);
    ++*simulations;
    if (!r.failure.empty()) break;
    if (!r.peak_passed) {
      expected *= 4.0;
      continue;
    }
    const double reached = r.strain_at_peak / ls.strain_rate * vbar / s.height;
    if (reached >= 0.6 * transits) break;
    expected = std::max(r.strain_at_peak, 1e-3 * expected_peak_strain);
  }
  return r;
}

// Elastic test: unbreakable bonds, compression to `strain`.
LabResult elastic_test(const LabSpecimen& s, solver::Material m, double strain, double vbar, double transits,
                       LabJournal* journal) {
  m.beta = 2.0;
  m.cohesion = 1e30;
  LabSettings ls;
  ls.strain_rate = quasi_static_strain_rate(strain, s.height, vbar, transits);
  ls.max_strain = strain;
  ls.sample_strain = strain / 100.0;
  return run_or_recall(journal, s, m, LabTestKind::compression, ls);
}

Measured measure(const std::vector<SeedTests>& tests, const Mix& mix) {
  std::vector<double> E, nu, fc, ft, ep, Et;
  const bool t_only = tension_only(mix);
  for (const SeedTests& t : tests) {
    const LabResult& main = t_only ? t.tension : t.compression;
    const SheetElasticity e = from_sheet({main.youngs_modulus, main.poisson_ratio}, mix.plane);
    E.push_back(e.youngs_modulus);
    nu.push_back(e.poisson_ratio);
    if (!t_only) fc.push_back(t.compression.peak_stress);
    ft.push_back(t.tension.peak_stress);
    ep.push_back(main.strain_at_peak);
    Et.push_back(from_sheet({t.tension.youngs_modulus, t.tension.poisson_ratio}, mix.plane).youngs_modulus);
  }
  Measured m;
  m.youngs_modulus = stats(E);
  m.poisson_ratio = stats(nu);
  m.compressive_strength = stats(fc);
  m.tensile_strength = stats(ft);
  m.strain_at_peak = stats(ep);
  m.tensile_modulus = stats(Et);
  return m;
}

// The micro-parameters at one point of the search.
struct Point {
  double alpha = 1.5;
  double scale = 1.0;        // on every spring
  double shear_ratio = 0.2;  // ks / kn
  double strain_limit = 1e-4;
  double kappa = 1.0;        // C / (k_n,p (β − 1) d)
  double crack_factor = 1.0; // a of softening_opening (fracture energy)
  double peak_strain = 0.0;  // ε_p of the pore-springs' compressive curve (0: linear), stage 6
  double shape = 2.0;        // its k
};

// Strengths scaled to the target modulus (see the design note at the top).
struct Predicted {
  double fc = 0.0, ft = 0.0, factor = 1.0;  // factor: E_target / E_measured
  double ratio() const { return ft > 0.0 ? fc / ft : 0.0; }
};

Predicted predict(const Measured& m, const Mix& mix) {
  Predicted p;
  const double E = m.youngs_modulus.mean;
  p.factor = E > 0.0 ? mix.youngs_modulus / E : 1.0;
  p.fc = m.compressive_strength.mean * p.factor;
  p.ft = m.tensile_strength.mean * p.factor;
  return p;
}

BondDensity mean_bond_density(const std::vector<LabSpecimen>& specimens, const SpecimenGeometry& g, double alpha) {
  BondDensity sum;
  for (const LabSpecimen& s : specimens) {
    const double m = s.max_diameter;  // interior window, one largest diameter from the faces
    int32_t div = 0;
    for (std::size_t k = 0; k < s.assembly.division_names.size(); ++k)
      if (s.assembly.division_names[k] == "specimen") div = static_cast<int32_t>(k);
    const BondDensity b = bond_density(s.assembly, div, alpha, m, m, g.width - m, g.height - m);
    sum.bonds += b.bonds / static_cast<double>(specimens.size());
    sum.touching += b.touching / static_cast<double>(specimens.size());
  }
  return sum;
}

class Calibrator {
 public:
  Calibrator(const Mix& mix, const CalibrationOptions& options) : mix_(mix), options_(options) {
    sheet_ = target_sheet(mix);
    vbar_ = std::sqrt(sheet_.youngs_modulus / mix.density);
    eps_c_ = mix.compressive_strength / sheet_.youngs_modulus;
    eps_t_ = mix.tensile_strength / sheet_.youngs_modulus;
  }

  Calibration run();

 private:
  void say(const std::string& line) {
    out_.log.push_back(line);
    if (options_.progress) options_.progress(line);
  }
  void make_specimens();
  ElasticStage elastic_stage(double alpha, Point& p);
  solver::Material material_at(const Point& p) const;
  Predicted strength(const Point& p, Evaluation* keep);
  std::array<double, 3> relative_errors(const Measured& m) const;
  double misfit(const Measured& m) const;  // largest error in tolerances; ≤ 1: all within
  double strain_factor(const Predicted& pr) const;
  struct Probe {
    double kappa = 0.0;
    Predicted pred;
  };
  void choose_alpha(Point& p, ElasticStage& st, Probe& lo, Probe& hi);
  // from: start the search at this point's κ, β − 1 and scale instead of between the probes.
  void fit_ratio(const Point& start, const Probe& lo, const Probe& hi, Point& final_point, Evaluation& ev,
                 const Point* from = nullptr);
  void fit_tension_only(const Point& start, Point& final_point, Evaluation& ev);
  std::optional<Stats> fracture_energy_at(const Point& p, int round);
  void tune_crack_factor(Point& p);
  void fit_with_fracture_energy(Point& start, const Probe& lo, const Probe& hi, Point& final_point, Evaluation& ev);
  double crack_factor_ = 1.0;  // a, once tuned (stage 1b): every later point starts with it
  bool softening_ = false;     // the mix has a G_f target (softening pore-springs)
  void finish(const Point& final_point, const Evaluation& ev, const ElasticStage& st);
  bool fits_strain_at_peak() const {
    return options_.fit_strain_at_peak && mix_.strain_at_peak > 0.0 && !tension_only(mix_);
  }
  void fit_strain_at_peak(Point& p, Evaluation& ev);

  const Mix& mix_;
  const CalibrationOptions& options_;
  Calibration out_;
  std::vector<LabSpecimen> specimens_;
  SheetElasticity sheet_;
  double vbar_ = 0.0, eps_c_ = 0.0, eps_t_ = 0.0;
  double d_mean_ = 0.0, phi_ = 0.0;
  ElasticInput input_;  // at the current bonding range
  int evaluations_ = 0, simulations_ = 0;
  static constexpr double kKappaLow = 0.1, kKappaHigh = 100.0;  // the fit's bounds
};

void Calibrator::make_specimens() {
  specimens_ = calibrate::make_specimens(mix_, options_.threads);
  double d = 0.0, phi = 0.0;
  out_.min_diameter = 1e300;
  out_.max_diameter = 0.0;
  for (const LabSpecimen& s : specimens_) {
    d += s.mean_diameter;
    phi += s.packing_fraction;
    out_.min_diameter = std::min(out_.min_diameter, s.min_diameter);
    out_.max_diameter = std::max(out_.max_diameter, s.max_diameter);
  }
  d_mean_ = d / static_cast<double>(specimens_.size());
  phi_ = phi / static_cast<double>(specimens_.size());
  out_.thickness = mix_.specimen.thickness;
  out_.mean_diameter = d_mean_;
  out_.packing_fraction = phi_;
  std::ostringstream o;
  o << mix_.specimen.width * 1e3 << " mm x " << mix_.specimen.height * 1e3 << " mm "
    << (mix_.specimen.triangular ? "triangular" : "random") << " specimen, " << specimens_.size() << " seeds, "
    << specimens_[0].free_discs << " free discs (seed " << specimens_[0].seed << "), mean diameter "
    << fmt("%.2f mm", d_mean_ * 1e3) << ", packing fraction " << fmt("%.3f", phi_);
  say(o.str());
}

solver::Material Calibrator::material_at(const Point& p) const {
  ElasticInput in = input_;
  in.stiffness_scale = p.scale;
  in.shear_ratio = p.shear_ratio;
  in.strain_limit = p.strain_limit;
  in.cohesion_ratio = p.kappa;
  in.alpha = p.alpha;
  in.crack_factor = p.crack_factor;
  solver::Material m = material_from_elastic(in);
  m.compression_peak_strain = p.peak_strain;
  m.compression_shape = p.shape;
  return m;
}

// Stage 1 at one bonding range: bond density, wave-speed stiffness, then elastic virtual tests
// refine ks/kn (Poisson's ratio, secant in ln(ks/kn)) and the scale (E, one factor).
ElasticStage Calibrator::elastic_stage(double alpha, Point& p) {
  ElasticStage st;
  st.bond_density = mean_bond_density(specimens_, mix_.specimen, alpha);
  input_ = calibration_input(mix_, specimens_, alpha);
  st.effective_density = st.bond_density.effective(mix_.pore_share);
  st.waves = wave_speeds(mix_.youngs_modulus, mix_.poisson_ratio, mix_.density, mix_.plane);
  st.lattice = composite_stiffness(st.waves, mix_.density, mix_.specimen.thickness, st.effective_density);
  st.shear_ratio_lattice = st.lattice.ks / st.lattice.kn;
  p.alpha = alpha;
  p.scale = 1.0;
  p.shear_ratio = mix_.shear_ratio.value_or(std::max(st.shear_ratio_lattice, 0.02));
  auto r_affine = [](double nu) { return (1.0 - 3.0 * nu) / (1.0 + nu); };  // inverse of ν = (1 − r)/(3 + r)
  const double strain = 0.3 * (tension_only(mix_) ? eps_t_ : eps_c_);
  double prev_r = 0.0, prev_nu = 0.0, nu = 0.0, E = 0.0;
  for (int it = 0; it < 6; ++it) {
    const solver::Material m = material_at(p);
    std::vector<LabResult> res(specimens_.size());
    parallel_for(static_cast<int64_t>(specimens_.size()), options_.threads, [&](int64_t k) {
      const auto i = static_cast<std::size_t>(k);
      res[i] = elastic_test(specimens_[i], m, strain, vbar_, options_.transits_elastic, options_.journal);
    });
    simulations_ += static_cast<int>(res.size());
    std::vector<double> nus, Es;
    for (const LabResult& r : res) {
      nus.push_back(r.poisson_ratio);
      Es.push_back(r.youngs_modulus);
    }
    nu = stats(nus).mean;
    E = stats(Es).mean;
    st.iterations = it + 1;
    say("  elastic test " + std::to_string(it + 1) + ": ks/kn = " + fmt("%.3f", p.shear_ratio) + " -> sheet E " +
        gpa(E) + " (target " + gpa(sheet_.youngs_modulus) + "), nu " + fmt("%.3f", nu) + " (target " +
        fmt("%.3f", sheet_.poisson_ratio) + ")");
    if (mix_.shear_ratio || std::abs(nu - sheet_.poisson_ratio) < 0.01) break;
    double next;
    if (it == 0 || std::abs(nu - prev_nu) < 1e-4) {
      const double ra = r_affine(nu), rt = r_affine(sheet_.poisson_ratio);
      if (ra <= 0.0) next = 2.0 * p.shear_ratio;
      else if (rt <= 0.0) next = 0.5 * p.shear_ratio;
      else next = p.shear_ratio * rt / ra;
    } else {
      const double a = std::log(prev_r), b = std::log(p.shear_ratio);
      next = std::exp(b + (sheet_.poisson_ratio - nu) * (b - a) / (nu - prev_nu));
    }
    next = std::clamp(next, 0.01, 10.0);
    if (std::abs(next - p.shear_ratio) < 1e-3 * p.shear_ratio) break;
    prev_r = p.shear_ratio;
    prev_nu = nu;
    p.shear_ratio = next;
  }
  p.scale = E > 0.0 ? sheet_.youngs_modulus / E : 1.0;
  st.shear_ratio = p.shear_ratio;
  st.poisson_elastic = nu;
  st.stiffness_scale = p.scale;
  return st;
}

Predicted Calibrator::strength(const Point& p, Evaluation* keep) {
  Evaluation e = evaluate(specimens_, material_at(p), mix_, options_);
  simulations_ += e.simulations;
  ++evaluations_;
  const Predicted pr = predict(e.measured, mix_);
  if (keep) *keep = std::move(e);
  return pr;
}

std::array<double, 3> Calibrator::relative_errors(const Measured& m) const {
  const double fc = tension_only(mix_) ? 0.0 : m.compressive_strength.mean / mix_.compressive_strength - 1.0;
  return {fc, m.tensile_strength.mean / mix_.tensile_strength - 1.0, m.youngs_modulus.mean / mix_.youngs_modulus - 1.0};
}

double Calibrator::misfit(const Measured& m) const {
  const auto [rc, rt, rE] = relative_errors(m);
  const double tol = options_.strength_tolerance;
  return std::max({std::abs(rc) / tol, std::abs(rt) / tol, std::abs(rE) / options_.modulus_tolerance});
}

// The factor on β − 1 that puts the strengths on target (by the priority) at the same κ.
double Calibrator::strain_factor(const Predicted& pr) const {
  if (!(pr.ft > 0.0)) return 1.0;
  const double lt = mix_.tensile_strength / pr.ft;
  if (tension_only(mix_) || !(pr.fc > 0.0)) return std::clamp(lt, 0.2, 5.0);
  const double lc = mix_.compressive_strength / pr.fc;
  double f = std::sqrt(lc * lt);
  if (mix_.priority == Priority::compressive) f = lc;
  if (mix_.priority == Priority::tensile) f = lt;
  return std::clamp(f, 0.2, 5.0);
}

// Stage 2: a bonding range at which the target f'c/f_t lies between the ratios of the lowest and
// the highest cohesion; starting at 1.5 (or the mix's α), in steps of 0.15 towards the target.
void Calibrator::choose_alpha(Point& best, ElasticStage& best_stage, Probe& probe_lo, Probe& probe_hi) {
  const double target = mix_.compressive_strength / mix_.tensile_strength;
  const double alpha_min = 1.05, alpha_max = 2.1, step = 0.15;
  double alpha = mix_.alpha.value_or(1.5);
  int direction = 0;
  for (int rung = 0; rung < 8; ++rung) {
    Point p;
    const ElasticStage st = elastic_stage(alpha, p);
    p.strain_limit = eps_t_;
    p.crack_factor = crack_factor_;
    auto probe = [&](double kappa) {
      Point q = p;
      q.kappa = kappa;
      return Probe{kappa, strength(q, nullptr)};
    };
    // f'c/f_t rises with κ; probe inside first, then the bound on the target's side if needed.
    Probe lo = probe(1.0), hi = probe(10.0);
    if (target > hi.pred.ratio() * 0.97) {
      lo = hi;
      hi = probe(kKappaHigh);
    } else if (target < lo.pred.ratio() * 1.03) {
      hi = lo;
      lo = probe(kKappaLow);
    }
    out_.ratio_ranges.push_back({alpha, std::min(lo.pred.ratio(), hi.pred.ratio()),
                                 std::max(lo.pred.ratio(), hi.pred.ratio()), lo.kappa, hi.kappa});
    const RatioRange& rr = out_.ratio_ranges.back();
    say("alpha " + fmt("%.2f", alpha) + ": bond density " + fmt("%.2f", st.bond_density.bonds) + " (touching " +
        fmt("%.2f", st.bond_density.touching) + "), f'c/f_t " + fmt("%.1f", rr.low) + " at C/(kn(beta-1)d) = " +
        fmt("%.3g", lo.kappa) + " to " + fmt("%.1f", rr.high) + " at " + fmt("%.3g", hi.kappa) + "; target " +
        fmt("%.1f", target));
    best = p;
    best_stage = st;
    probe_lo = lo;
    probe_hi = hi;
    if (mix_.alpha) break;
    int want = 0;
    if (target > rr.high * 0.97 && hi.kappa >= kKappaHigh) want = +1;
    else if (target < rr.low * 1.03 && lo.kappa <= kKappaLow) want = -1;
    if (want == 0 || (direction != 0 && want != direction)) break;
    const double next = alpha + want * step;
    if (next < alpha_min - 1e-9 || next > alpha_max + 1e-9) break;
    direction = want;
    alpha = next;
  }
}

// Stage 3: NLopt on x = ln κ. At a fixed κ both strengths scale with β − 1 (a strain limit λ
// times larger stretches every force and strain at failure by λ), so f'c/f_t depends on κ alone
// and β − 1 follows from the strengths by that proportion. NLopt moves κ to match f'c/f_t; every
// trial carries over the β − 1 and the stiffness scale that the previous trial called for, so
// the trial that meets all targets is itself the measurement.
void Calibrator::fit_ratio(const Point& start, const Probe& lo, const Probe& hi, Point& final_point, Evaluation& ev,
                           const Point* from) {
  const double target = mix_.compressive_strength / mix_.tensile_strength;
  // Start: ln(f'c/f_t) linear in ln κ between the two probes that bracket the target.
  const double la = std::log(std::max(lo.pred.ratio(), 1e-9)), lb = std::log(std::max(hi.pred.ratio(), 1e-9));
  const double w = std::abs(lb - la) > 1e-6 ? std::clamp((std::log(target) - la) / (lb - la), 0.0, 1.0) : 0.5;
  double x0 = std::log(lo.kappa) + w * (std::log(hi.kappa) - std::log(lo.kappa));
  if (options_.start_cohesion_ratio > 0.0) x0 = std::log(options_.start_cohesion_ratio);
  const Predicted mid{(1.0 - w) * lo.pred.fc + w * hi.pred.fc, (1.0 - w) * lo.pred.ft + w * hi.pred.ft,
                      (1.0 - w) * lo.pred.factor + w * hi.pred.factor};
  double eps = start.strain_limit * strain_factor(mid);
  double scale = start.scale * (mid.factor > 0.8 && mid.factor < 1.25 ? mid.factor : 1.0);
  if (from) {
    x0 = std::log(std::clamp(from->kappa, kKappaLow, kKappaHigh));
    eps = from->strain_limit;
    scale = from->scale;
  }
  double best_J = 1e300, best_raw = 1e300;
  Point best_fit = start, accepted_point = start;
  Predicted best_pred;
  Evaluation accepted;
  Objective objective = [&](const std::vector<double>& x, bool* stop) {
    Point p = start;
    p.scale = scale;
    p.strain_limit = eps;
    p.kappa = std::exp(x[0]);
    Evaluation e;
    const Predicted pr = strength(p, &e);
    const double lr = pr.ratio() > 0.0 ? std::log(pr.ratio() / target) : 10.0;
    const double J = lr * lr;
    const auto [rc, rt, rE] = relative_errors(e.measured);
    const double raw = misfit(e.measured);
    if (J < best_J) {
      best_J = J;
      best_fit = p;
      best_pred = pr;
    }
    if (raw < best_raw) {
      best_raw = raw;
      accepted = e;
      accepted_point = p;
    }
    say("  fit " + std::to_string(evaluations_) + ": C/(kn(beta-1)d) = " + fmt("%.3f", p.kappa) + ", beta-1 = " +
        fmt("%.3e", p.strain_limit) + " -> f'c/f_t " + fmt("%.2f", pr.ratio()) + "; f'c " +
        mpa(e.measured.compressive_strength.mean) + " (" + pct(rc) + "), f_t " + mpa(e.measured.tensile_strength.mean) +
        " (" + pct(rt) + "), E " + gpa(e.measured.youngs_modulus.mean) + " (" + pct(rE) + ")");
    eps *= strain_factor(pr);
    if (pr.factor > 0.0) scale *= pr.factor;
    // Stop with a margin (two thirds of each tolerance); a trial within the tolerance is still
    // accepted at the end if none gets that close.
    if (raw <= 2.0 / 3.0) *stop = true;
    return J;
  };
  FitOptions fo;
  fo.algorithm = options_.algorithm;
  fo.max_evaluations = options_.max_evaluations;
  fo.initial_step = 0.2;
  fo.x_tolerance = 1e-3;
  const int before = evaluations_;
  const FitResult fr = fit(objective, {x0}, {{std::log(kKappaLow)}, {std::log(kKappaHigh)}}, fo);
  out_.algorithm = fr.algorithm;
  out_.fit_evaluations = evaluations_ - before;
  say("fit (" + fr.algorithm + "): " + fr.stop_reason + " after " + std::to_string(fr.evaluations) + " evaluations");

  // Stage 4: accept the trial that met the targets; otherwise take the best f'c/f_t with β − 1
  // and the scale corrected, and measure it again.
  final_point = accepted_point;
  ev = accepted;
  if (best_raw <= 1.0) return;
  // Stage 4a: with softening springs f'c/f_t depends on β − 1 as well as κ (u_f/u₀ changes with
  // β), so the 1D search on κ with β carried along can settle short of the ratio (C30: 9.2 for
  // 10.3). Then both move at once: NLopt on (ln κ, ln(β − 1)) minimising the squared log errors
  // of both strengths, from the best trial, the stiffness scale carried along.
  if (softening_) {
    Point base = accepted_point;
    double scale2 = base.scale;
    double raw2 = best_raw;
    Objective both = [&](const std::vector<double>& x, bool* stop) {
      Point p = base;
      p.kappa = std::exp(x[0]);
      p.strain_limit = std::exp(x[1]);
      p.scale = scale2;
      Evaluation e;
      const Predicted pr = strength(p, &e);
      const auto [rc, rt, rE] = relative_errors(e.measured);
      const double raw = misfit(e.measured);
      say("  fit " + std::to_string(evaluations_) + " (kappa, beta): C/(kn(beta-1)d) = " + fmt("%.3f", p.kappa) +
          ", beta-1 = " + fmt("%.3e", p.strain_limit) + " -> f'c " + mpa(e.measured.compressive_strength.mean) + " (" +
          pct(rc) + "), f_t " + mpa(e.measured.tensile_strength.mean) + " (" + pct(rt) + "), E " +
          gpa(e.measured.youngs_modulus.mean) + " (" + pct(rE) + ")");
      if (raw < raw2) {
        raw2 = raw;
        final_point = p;
        ev = e;
      }
      if (pr.factor > 0.0) scale2 *= pr.factor;
      if (raw <= 2.0 / 3.0) *stop = true;
      const double lc = pr.fc > 0.0 ? std::log(pr.fc / mix_.compressive_strength) : 10.0;
      const double lt = pr.ft > 0.0 ? std::log(pr.ft / mix_.tensile_strength) : 10.0;
      return lc * lc + lt * lt;
    };
    FitOptions f2 = fo;
    f2.max_evaluations = 16;
    f2.initial_step = 0.1;
    const double e0 = std::log(base.strain_limit);
    const FitResult r2 = fit(both, {std::log(base.kappa), e0},
                             {{std::log(kKappaLow), e0 - std::log(3.0)}, {std::log(kKappaHigh), e0 + std::log(3.0)}}, f2);
    out_.fit_evaluations += r2.evaluations;
    say("fit on (kappa, beta) (" + r2.algorithm + "): " + r2.stop_reason + " after " + std::to_string(r2.evaluations) +
        " evaluations");
    if (raw2 <= 1.0) return;
  }
  final_point = best_fit;
  final_point.strain_limit *= strain_factor(best_pred);
  final_point.scale *= best_pred.factor;
  for (int pass = 0; pass < 2; ++pass) {
    const Predicted pr = strength(final_point, &ev);
    const auto [rc, rt, rE] = relative_errors(ev.measured);
    say("verification " + std::to_string(pass + 1) + ": f'c " + mpa(ev.measured.compressive_strength.mean) + " (" +
        pct(rc) + "), f_t " + mpa(ev.measured.tensile_strength.mean) + " (" + pct(rt) + "), E " +
        gpa(ev.measured.youngs_modulus.mean) + " (" + pct(rE) + ")");
    // Done when within tolerance, or (out of reach) when the misfit is split as asked and E holds.
    const bool balanced = std::abs(std::log(strain_factor(pr))) < 0.5 * options_.strength_tolerance;
    if (misfit(ev.measured) <= 1.0 || (balanced && std::abs(rE) <= options_.modulus_tolerance)) break;
    final_point.strain_limit *= strain_factor(pr);
    final_point.scale *= pr.factor;
  }
}

// Stage 1b and 5: the fracture energy. Tension tests run on into their softening tail give the
// work of fracture G_f per ligament area; the crack factor a scales u_f, and G_f with it (each
// spring releases a·π·G_f·t·L/(2S) whatever β and C, so G_f follows a alone to first order), but
// a moves f'c/f_t a lot. So a is tuned first, after the elastic stage at a first guess of β and
// κ, before the bonding range is chosen (stage 2 probes at that a); after the strength fit G_f is
// measured again, and if it is out of tolerance a is tuned there and the fit repeated from the
// result, once.
std::optional<Stats> Calibrator::fracture_energy_at(const Point& p, int round) {
  const solver::Material m = material_at(p);
  const FractureEnergy fe = measure_fracture_energy(specimens_, m, mix_, options_);
  simulations_ += static_cast<int>(fe.tests.size());
  if (fe.reached == 0) {
    say("fracture energy: no tension test reached its tail (2% of the peak) within the strain limit; G_f not measured");
    return std::nullopt;
  }
  const double err = fe.energy.mean / mix_.fracture_energy - 1.0;
  say("fracture energy " + std::to_string(round) + ": crack factor " + fmt("%.3f", p.crack_factor) + ", u_f " +
      fmt("%.3g um", m.softening_opening * 1e6) + " -> G_f " + fmt("%.1f J/m2", fe.energy.mean) + " (" + pct(err) +
      ", target " + fmt("%.1f", mix_.fracture_energy) + ", " + std::to_string(fe.reached) + " of " +
      std::to_string(fe.tests.size()) + " seeds)");
  return fe.energy;
}

void Calibrator::tune_crack_factor(Point& p) {
  for (int round = 1; round <= 3; ++round) {
    const std::optional<Stats> G = fracture_energy_at(p, round);
    if (!G || std::abs(G->mean / mix_.fracture_energy - 1.0) <= 0.5 * options_.fracture_energy_tolerance) return;
    p.crack_factor *= std::clamp(mix_.fracture_energy / G->mean, 0.25, 4.0);
  }
}

void Calibrator::fit_with_fracture_energy(Point& start, const Probe& lo, const Probe& hi, Point& final_point,
                                          Evaluation& ev) {
  fit_ratio(start, lo, hi, final_point, ev);
  if (!(mix_.fracture_energy > 0.0) || !options_.fit_fracture_energy) return;
  for (int again = 0; again < 2; ++again) {
    const std::optional<Stats> G = fracture_energy_at(final_point, 0);
    if (!G) return;
    ev.measured.fracture_energy = *G;
    if (again == 1 || std::abs(G->mean / mix_.fracture_energy - 1.0) <= options_.fracture_energy_tolerance) return;
    Point from = final_point;
    tune_crack_factor(from);
    crack_factor_ = start.crack_factor = from.crack_factor;
    fit_ratio(start, lo, hi, final_point, ev, &from);
  }
}

// Stage 6: the strain at peak. With E, f'c and f_t fitted and the pore-springs linear in
// compression, the compression test peaks near f'c/E (about half of concrete's ε_c1): the
// specimen splits before anything bends its curve. The compressive curve of the springs
// (laws/pore_spring.hpp) bends it: here with k = 1.05, a spring nearly elastic–perfectly
// plastic that yields at ε_p = ρ·(β − 1), so that the specimen's curve bends as its springs
// yield one after another and the contacts (linear) carry the rest; a larger cohesion ratio κ
// defers the shear failure that ends the test. The scale invariance of §7 still holds: the
// stiffness scale s multiplies every stress (E, f'c, f_t) and leaves strains; a factor λ on
// β − 1 and ε_p together multiplies f'c, f_t and ε_c1 and leaves E. So four numbers depend on
// the shape (κ, ρ) alone, not on s and λ:
//   y0 = ln(f'c/f_t), y1 = ln(E·ε_c1/f'c)            (the shape's targets R1, R2),
//   y2 = ln(E/s),     y3 = ln(√(f'c·f_t)/(s·(β − 1))) (the s and β − 1 that hit E and the strengths).
// Measured on C30 (docs/calibration.md): R2 is largest near ρ = 5 (2.66 at κ = 10) and falls
// towards the linear spring's 1.1 as ρ grows, so ρ ≥ 5 is the branch on which R2 is monotonic.
// Newton steps on (y0, y1) over (ln κ, ln ρ) with a Broyden-updated 4×2 Jacobian inside a trust
// region (a worse trial halves it and the next step starts again from the best shape); rows y2
// and y3 predict the scales each trial needs. Once the shape is on target, the remaining trials
// correct s and β − 1 at that shape. At most strain_at_peak_evaluations; the trial kept is the
// one with E, f'c and f_t within their tolerances and the smallest error in tolerances (ε_c1's
// being strain_at_peak_tolerance); a trial that misses a strength never beats one that keeps
// them, so if none keeps them the linear result stays. Then G_f is measured again and, if off,
// the crack factor retuned and β − 1 and s put back on the strengths.
void Calibrator::fit_strain_at_peak(Point& p, Evaluation& ev) {
  if (!fits_strain_at_peak()) return;
  const double target = mix_.strain_at_peak;
  say("strain at peak: target " + fmt("%.2f permil", target * 1e3) + ", measured " +
      fmt("%.2f permil", ev.measured.strain_at_peak.mean * 1e3) + " with linear springs in compression");
  if (std::abs(ev.measured.strain_at_peak.mean / target - 1.0) <= options_.strain_at_peak_tolerance) return;
  const double fct = mix_.compressive_strength, ftt = mix_.tensile_strength, Et = mix_.youngs_modulus;
  const double goal[2] = {std::log(fct / ftt), std::log(Et * target / fct)};
  constexpr double kShape = 1.05, kRhoLow = 5.0, kRhoHigh = 80.0;
  const double lo[2] = {std::log(kKappaLow), std::log(kRhoLow)}, hi[2] = {std::log(kKappaHigh), std::log(kRhoHigh)};
  double J[4][2] = {{0.65, 0.33}, {-0.1, -0.43}, {-0.3, 0.12}, {0.33, 0.17}};
  double x[2] = {std::log(std::clamp(2.0 * p.kappa, kKappaLow, kKappaHigh)), std::log(6.0)};
  double scale = p.scale, strain_limit = p.strain_limit;
  // A trial's score: the largest error in tolerances; but E and the strengths come first, so a
  // trial that keeps them within theirs beats one that does not, whatever its ε_c1.
  auto score = [&](const Measured& m) {
    const double re = std::abs(m.strain_at_peak.mean / target - 1.0) / options_.strain_at_peak_tolerance;
    const double rs = misfit(m);
    return rs <= 1.0 ? std::max(rs, re) : 1e3 + std::max(rs, re);
  };
  Point best = p;
  Evaluation best_ev = ev;
  double best_score = score(ev.measured);
  double base_x[2] = {x[0], x[1]}, base_y[4] = {0, 0, 0, 0}, base_shape = 1e300;  // the best shape so far
  double prev_y[4] = {0, 0, 0, 0}, prev_x[2] = {0, 0};
  bool have_prev = false;
  double radius = 0.3;  // trust region in (ln κ, ln ρ), the max norm
  for (int it = 0; it < options_.strain_at_peak_evaluations; ++it) {
    Point q = p;
    q.kappa = std::exp(x[0]);
    q.shape = kShape;
    q.scale = scale;
    q.strain_limit = strain_limit;
    q.peak_strain = std::exp(x[1]) * strain_limit;
    Evaluation e;
    strength(q, &e);
    const Measured& m = e.measured;
    const double eps = m.strain_at_peak.mean, fc = m.compressive_strength.mean, ft = m.tensile_strength.mean,
                 E = m.youngs_modulus.mean;
    const double s = score(m);
    const auto [rc, rt, rE] = relative_errors(m);
    say("  strain at peak " + std::to_string(it + 1) + ": kappa " + fmt("%.3g", q.kappa) + ", eps_p " +
        fmt("%.3g", std::exp(x[1])) + " x beta-1, beta-1 " + fmt("%.3g", q.strain_limit) + ", scale " +
        fmt("%.3g", q.scale) + " -> strain at peak " + fmt("%.2f permil", eps * 1e3) + " (" + pct(eps / target - 1.0) +
        "), f'c " + mpa(fc) + " (" + pct(rc) + "), f_t " + mpa(ft) + " (" + pct(rt) + "), E " + gpa(E) + " (" + pct(rE) +
        ")");
    if (s < best_score) {
      best_score = s;
      best = q;
      best_ev = e;
    }
    if (s <= 1.0 || !(eps > 0.0 && fc > 0.0 && ft > 0.0 && E > 0.0)) break;
    const double y[4] = {std::log(fc / ft), std::log(E * eps / fc), std::log(E / q.scale),
                         std::log(std::sqrt(fc * ft) / (q.scale * q.strain_limit))};
    if (have_prev) {  // Broyden: J += (Δy − J·Δx)·Δxᵀ/|Δx|²
      const double dx[2] = {x[0] - prev_x[0], x[1] - prev_x[1]};
      const double n2 = dx[0] * dx[0] + dx[1] * dx[1];
      if (n2 > 1e-6)
        for (int r = 0; r < 4; ++r) {
          const double miss = y[r] - prev_y[r] - (J[r][0] * dx[0] + J[r][1] * dx[1]);
          for (int c = 0; c < 2; ++c) J[r][c] += miss * dx[c] / n2;
        }
    }
    std::copy(y, y + 4, prev_y);
    std::copy(x, x + 2, prev_x);
    have_prev = true;
    // The shape's misfit in its tolerances: f'c/f_t to 2%, E·ε_c1/f'c to half of ε_c1's.
    const double shape_miss =
        std::max(std::abs(goal[0] - y[0]) / 0.02, std::abs(goal[1] - y[1]) / (0.5 * options_.strain_at_peak_tolerance));
    const bool again = it > 0 && std::abs(x[0] - base_x[0]) < 1e-9 && std::abs(x[1] - base_x[1]) < 1e-9;
    if (again || shape_miss < base_shape) {  // at the same shape, the newer scales count
      if (!again) radius = std::min(0.5, 1.5 * radius);
      base_shape = shape_miss;
      std::copy(x, x + 2, base_x);
      std::copy(y, y + 4, base_y);
    } else {
      radius *= 0.5;
    }
    double d[2] = {0.0, 0.0};
    if (base_shape > 1.0) {  // step the shape from the best one; else only the scales move
      const double r0 = goal[0] - base_y[0], r1 = goal[1] - base_y[1];
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      if (std::abs(det) > 1e-4) {
        d[0] = (r0 * J[1][1] - J[0][1] * r1) / det;
        d[1] = (J[0][0] * r1 - J[1][0] * r0) / det;
      } else {
        d[0] = r0 / 0.65;
        d[1] = r1 / -0.43;
      }
      // ρ at a bound (R2 beyond the branch's reach): ρ stays there and κ alone takes f'c/f_t.
      const double x1 = std::clamp(base_x[1] + d[1], lo[1], hi[1]);
      if (x1 != base_x[1] + d[1] && std::abs(J[0][0]) > 1e-3) {
        d[1] = x1 - base_x[1];
        d[0] = (r0 - J[0][1] * d[1]) / J[0][0];
      }
      const double len = std::max(std::abs(d[0]), std::abs(d[1]));
      if (len > radius) d[0] *= radius / len, d[1] *= radius / len;
    }
    for (int c = 0; c < 2; ++c) x[c] = std::clamp(base_x[c] + d[c], lo[c], hi[c]);
    const double dx[2] = {x[0] - base_x[0], x[1] - base_x[1]};
    // The scales the next shape needs, from rows y2 and y3 at the best shape (each at most ×2 per step).
    const double E_per_scale = std::exp(base_y[2] + J[2][0] * dx[0] + J[2][1] * dx[1]);
    const double strength_per = std::exp(base_y[3] + J[3][0] * dx[0] + J[3][1] * dx[1]);
    scale = std::clamp(Et / E_per_scale, 0.5 * q.scale, 2.0 * q.scale);
    strain_limit = std::clamp(std::sqrt(fct * ftt) / (scale * strength_per), 0.5 * q.strain_limit, 2.0 * q.strain_limit);
  }
  p = best;
  ev = std::move(best_ev);
  if (!(mix_.fracture_energy > 0.0) || !options_.fit_fracture_energy || p.peak_strain == 0.0) return;
  // The curve moves G_f (C30: +21%); the crack factor is retuned, which moves f_t, so β − 1 and
  // s are put back on the strengths at the same shape (ε_p stays ρ·(β − 1)), at most twice.
  std::optional<Stats> G = fracture_energy_at(p, 0);
  if (G && std::abs(G->mean / mix_.fracture_energy - 1.0) > options_.fracture_energy_tolerance) {
    tune_crack_factor(p);
    const double rho = p.peak_strain / p.strain_limit;
    Point q = p;
    for (int pass = 0; pass < 3; ++pass) {
      Evaluation e;
      const Predicted pr = strength(q, &e);
      const auto [rc, rt, rE] = relative_errors(e.measured);
      say("  strain at peak, G_f retuned " + std::to_string(pass + 1) + ": strain at peak " +
          fmt("%.2f permil", e.measured.strain_at_peak.mean * 1e3) + " (" +
          pct(e.measured.strain_at_peak.mean / target - 1.0) + "), f'c " + mpa(e.measured.compressive_strength.mean) +
          " (" + pct(rc) + "), f_t " + mpa(e.measured.tensile_strength.mean) + " (" + pct(rt) + "), E " +
          gpa(e.measured.youngs_modulus.mean) + " (" + pct(rE) + ")");
      if (pass == 0 || score(e.measured) < score(ev.measured)) {
        p = q;
        ev = std::move(e);
      }
      if (score(ev.measured) <= 2.0 / 3.0 || pass == 2) break;  // with a margin, as the strength fit
      q.strain_limit *= strain_factor(pr);
      q.peak_strain = rho * q.strain_limit;
      q.scale *= pr.factor;
    }
    G = fracture_energy_at(p, 0);
  }
  if (G) ev.measured.fracture_energy = *G;
}

// Tension only (steel): κ high (bonds break in tension), β − 1 and the scale by fixed-point
// iteration on f_t and E.
void Calibrator::fit_tension_only(const Point& start, Point& final_point, Evaluation& ev) {
  Point p = start;
  p.kappa = kKappaHigh;
  p.strain_limit = eps_t_;
  double best_raw = 1e300;
  const int before = evaluations_;
  for (int it = 0; it < std::max(1, options_.max_evaluations); ++it) {
    Evaluation e;
    const Predicted pr = strength(p, &e);
    const auto errors = relative_errors(e.measured);
    say("  fit " + std::to_string(evaluations_) + ": beta-1 = " + fmt("%.3e", p.strain_limit) + " -> f_t " +
        mpa(e.measured.tensile_strength.mean) + " (" + pct(errors[1]) + "), E " + gpa(e.measured.youngs_modulus.mean) +
        " (" + pct(errors[2]) + ")");
    const double raw = misfit(e.measured);
    if (raw < best_raw) {
      best_raw = raw;
      final_point = p;
      ev = e;
    }
    if (raw <= 1.0) break;
    p.strain_limit *= strain_factor(pr);
    p.scale *= pr.factor;
  }
  out_.algorithm = "fixed point on beta and the stiffness scale (tension only)";
  out_.fit_evaluations = evaluations_ - before;
}

void Calibrator::finish(const Point& final_point, const Evaluation& ev, const ElasticStage& st) {
  out_.material = material_at(final_point);
  out_.strain_limit = final_point.strain_limit;
  out_.cohesion_ratio = final_point.kappa;
  out_.crack_factor = final_point.crack_factor;
  out_.compression_peak_strain = final_point.peak_strain;
  out_.elastic = st;
  out_.elastic.stiffness_scale = final_point.scale;
  out_.tests = ev.tests;
  out_.measured = ev.measured;

  // Quasi-static check: every seed again at half the rate.
  if (options_.rate_check) {
    const Evaluation half = evaluate(specimens_, out_.material, mix_, options_, 0.5);
    simulations_ += half.simulations;
    auto change = [](double a, double b) { return b > 0.0 ? std::abs(a - b) / b : 0.0; };
    out_.rate_change_compression =
        change(half.measured.compressive_strength.mean, ev.measured.compressive_strength.mean);
    out_.rate_change_tension = change(half.measured.tensile_strength.mean, ev.measured.tensile_strength.mean);
    for (std::size_t k = 0; k < ev.tests.size(); ++k) {
      if (!out_.tension_only)
        out_.rate_change_seed_max = std::max(out_.rate_change_seed_max,
            change(half.tests[k].compression.peak_stress, ev.tests[k].compression.peak_stress));
      out_.rate_change_seed_max =
          std::max(out_.rate_change_seed_max, change(half.tests[k].tension.peak_stress, ev.tests[k].tension.peak_stress));
    }
    say("half the loading rate changes the mean peak by " + fmt("%.2f%%", 100.0 * out_.rate_change_compression) +
        " (compression), " + fmt("%.2f%%", 100.0 * out_.rate_change_tension) + " (tension); one seed's peak by up to " +
        fmt("%.1f%%", 100.0 * out_.rate_change_seed_max));
  }

  const auto [ec, et, eE] = relative_errors(out_.measured);
  const double tol = options_.strength_tolerance;
  std::string rate_note;
  if (options_.rate_check && std::max(out_.rate_change_compression, out_.rate_change_tension) > 0.02)
    rate_note = "halving the loading rate changed the mean peak by " +
                fmt("%.1f%%", 100.0 * std::max(out_.rate_change_compression, out_.rate_change_tension)) +
                " (more than 2%): the seeds' crack paths branched; more seeds narrow it";
  out_.objective = std::pow(std::log1p(ec), 2) + std::pow(std::log1p(et), 2);
  out_.reached = misfit(out_.measured) <= 1.0;
  if (!out_.reached) {
    std::ostringstream o;
    bool ratio_out = false;
    if (!out_.tension_only) {
      const double target = mix_.compressive_strength / mix_.tensile_strength;
      double rlo = 1e300, rhi = 0.0, alo = 0.0, ahi = 0.0;
      bool lo_bound = false, hi_bound = false;
      for (const RatioRange& r : out_.ratio_ranges) {
        if (r.low < rlo) { rlo = r.low; alo = r.alpha; lo_bound = r.kappa_low <= kKappaLow; }
        if (r.high > rhi) { rhi = r.high; ahi = r.alpha; hi_bound = r.kappa_high >= kKappaHigh; }
      }
      // Out of reach only where the fit's bound on κ was probed (f'c/f_t rises with κ).
      ratio_out = (target > rhi * (1.0 + tol) && hi_bound) || (target < rlo * (1.0 - tol) && lo_bound);
      if (ratio_out)
        o << "f'c/f_t = " << fmt("%.1f", target) << " is out of reach: the model reaches " << fmt("%.1f", rlo)
          << " (alpha " << fmt("%.2f", alo) << ") to " << fmt("%.1f", rhi) << " (alpha " << fmt("%.2f", ahi)
          << "); nearest fit (priority " << priority_name(mix_.priority) << "): ";
    }
    if (!ratio_out) o << "targets not met within tolerance: ";
    if (!out_.tension_only) o << "f'c " << mpa(out_.measured.compressive_strength.mean) << " (" << pct(ec) << "), ";
    o << "f_t " << mpa(out_.measured.tensile_strength.mean) << " (" << pct(et) << "), E "
      << gpa(out_.measured.youngs_modulus.mean) << " (" << pct(eE) << ")";
    out_.note = o.str();
  }
  if (!rate_note.empty()) out_.note += (out_.note.empty() ? "" : "; ") + rate_note;
  if (fits_strain_at_peak()) {
    const double eE = out_.measured.strain_at_peak.mean / mix_.strain_at_peak - 1.0;
    if (!(std::abs(eE) <= options_.strain_at_peak_tolerance)) {
      out_.reached = false;
      out_.note += (out_.note.empty() ? "" : "; ") + ("strain at peak " + fmt("%.2f permil", out_.measured.strain_at_peak.mean * 1e3) +
                   " (" + pct(eE) + ") is outside its tolerance");
    }
  }
  const Stats& G = out_.measured.fracture_energy;
  if (mix_.fracture_energy > 0.0 && options_.fit_fracture_energy) {
    const double eG = G.mean > 0.0 ? G.mean / mix_.fracture_energy - 1.0 : -1.0;
    if (!(std::abs(eG) <= options_.fracture_energy_tolerance)) {
      out_.reached = false;
      out_.note += (out_.note.empty() ? "" : "; ") +
                   (G.mean > 0.0 ? "G_f " + fmt("%.1f J/m2", G.mean) + " (" + pct(eG) + ") is outside its tolerance"
                                 : std::string("G_f was not measured"));
    }
  }
  if (!out_.note.empty()) say(out_.note);
}

Calibration Calibrator::run() {
  const auto t0 = std::chrono::steady_clock::now();
  out_.mix = mix_;
  out_.tension_only = tension_only(mix_);
  make_specimens();
  Point start, final_point;
  ElasticStage stage;
  Evaluation ev;
  if (out_.tension_only) {
    stage = elastic_stage(mix_.alpha.value_or(1.5), start);
    fit_tension_only(start, final_point, ev);
  } else {
    softening_ = mix_.fracture_energy > 0.0;
    if (mix_.fracture_energy > 0.0 && options_.fit_fracture_energy) {
      // Stage 1b at the starting bonding range, β − 1 at the tensile strain and a middle κ.
      Point guess;
      elastic_stage(mix_.alpha.value_or(1.5), guess);
      guess.strain_limit = eps_t_;
      guess.kappa = 3.0;
      tune_crack_factor(guess);
      crack_factor_ = guess.crack_factor;
    }
    Probe lo, hi;
    choose_alpha(start, stage, lo, hi);
    fit_with_fracture_energy(start, lo, hi, final_point, ev);
    fit_strain_at_peak(final_point, ev);
  }
  finish(final_point, ev, stage);
  out_.evaluations = evaluations_;
  out_.simulations = simulations_;
  out_.recalled = options_.journal ? options_.journal->recalled() : 0;
  out_.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out_;
}

}  // namespace

Evaluation evaluate(const std::vector<LabSpecimen>& specimens, const solver::Material& material, const Mix& mix,
                    const CalibrationOptions& options, double rate_factor) {
  const SheetElasticity sheet = target_sheet(mix);
  const double vbar = std::sqrt(sheet.youngs_modulus / mix.density);
  // Springs with a compressive curve peak near the mix's ε_c1, not at f'c/E: the rate follows it.
  const double eps_c = material.compression_peak_strain > 0.0
                           ? std::max(mix.compressive_strength / sheet.youngs_modulus, mix.strain_at_peak)
                           : mix.compressive_strength / sheet.youngs_modulus;
  const double eps_t = mix.tensile_strength / sheet.youngs_modulus;
  const bool t_only = tension_only(mix);
  const auto n = static_cast<int64_t>(specimens.size());
  Evaluation e;
  e.tests.resize(specimens.size());
  std::vector<int> sims(static_cast<std::size_t>(2 * n), 0);
  const double tc = options.transits_compression / rate_factor, tt = options.transits_tension / rate_factor;
  parallel_for(2 * n, options.threads, [&](int64_t k) {
    const auto i = static_cast<std::size_t>(k / 2);
    SeedTests& t = e.tests[i];
    int* s = &sims[static_cast<std::size_t>(k)];
    if (k % 2 == 1) t.tension = quasi_static(specimens[i], material, LabTestKind::tension, eps_t, vbar, tt, s, options.journal);
    else if (!t_only) t.compression =
        quasi_static(specimens[i], material, LabTestKind::compression, eps_c, vbar, tc, s, options.journal);
  });
  for (std::size_t i = 0; i < specimens.size(); ++i) e.tests[i].seed = specimens[i].seed;
  for (int s : sims) e.simulations += s;
  e.measured = measure(e.tests, mix);
  return e;
}

FractureEnergy measure_fracture_energy(const std::vector<LabSpecimen>& specimens, const solver::Material& material,
                                       const Mix& mix, const CalibrationOptions& options) {
  const SheetElasticity sheet = target_sheet(mix);
  const double vbar = std::sqrt(sheet.youngs_modulus / mix.density);
  const double eps_t = mix.tensile_strength / sheet.youngs_modulus;
  FractureEnergy out;
  out.tests.resize(specimens.size());
  parallel_for(static_cast<int64_t>(specimens.size()), options.threads, [&](int64_t k) {
    const auto i = static_cast<std::size_t>(k);
    LabSettings ls;
    ls.strain_rate = quasi_static_strain_rate(eps_t, specimens[i].height, vbar, options.transits_tension);
    ls.sample_strain = eps_t / 500.0;
    ls.tail_fraction = 0.02;
    ls.max_strain = 10.0 * eps_t + 40.0 * material.softening_opening / specimens[i].height;
    out.tests[i] = run_or_recall(options.journal, specimens[i], material, LabTestKind::tension, ls);
  });
  std::vector<double> g;
  for (const LabResult& r : out.tests)
    if (r.tail_reached) g.push_back(r.fracture_energy);
  out.reached = static_cast<int>(g.size());
  if (!g.empty()) out.energy = stats(g);
  return out;
}

std::vector<LabSpecimen> make_specimens(const Mix& mix, int threads) {
  std::vector<LabSpecimen> out(mix.seeds.size());
  parallel_for(static_cast<int64_t>(mix.seeds.size()), threads, [&](int64_t k) {
    out[static_cast<std::size_t>(k)] = make_lab_specimen(mix.specimen, mix.seeds[static_cast<std::size_t>(k)]);
  });
  return out;
}

ElasticInput calibration_input(const Mix& mix, const std::vector<LabSpecimen>& specimens, double alpha) {
  ElasticInput in;
  in.youngs_modulus = mix.youngs_modulus;
  in.poisson_ratio = mix.poisson_ratio;
  in.density = mix.density;
  in.thickness = mix.specimen.thickness;
  double d = 0.0, phi = 0.0;
  for (const LabSpecimen& s : specimens) {
    d += s.mean_diameter;
    phi += s.packing_fraction;
  }
  const auto n = static_cast<double>(std::max<std::size_t>(1, specimens.size()));
  in.mean_diameter = d / n;
  in.packing_fraction = phi / n;
  in.plane = mix.plane;
  const BondDensity b = mean_bond_density(specimens, mix.specimen, alpha);
  in.bond_density = b.bonds;
  in.touching_density = b.touching;
  in.pore_share = mix.pore_share;
  in.alpha = alpha;
  in.pore_friction = mix.pore_friction;
  in.contact_friction = mix.contact_friction;
  in.dashpot_ratio = mix.dashpot_ratio;
  in.fracture_energy = mix.fracture_energy;
  in.crack_strain = mix.tensile_strength / mix.youngs_modulus;
  return in;
}

Calibration calibrate(const Mix& mix, const CalibrationOptions& options) {
  const bool t_only = tension_only(mix);
  if (!(mix.youngs_modulus > 0.0) || !(mix.density > 0.0) || !(mix.tensile_strength > 0.0) ||
      (!t_only && !(mix.tensile_strength < mix.compressive_strength)) ||
      !(mix.poisson_ratio > -1.0 && mix.poisson_ratio < 0.5) || mix.seeds.empty() ||
      !(mix.pore_share > 0.0 && mix.pore_share <= 1.0))
    throw std::invalid_argument("calibrate: inconsistent mix");
  return Calibrator(mix, options).run();
}

}  // namespace mdem::calibrate
