// Calibration of MDEM micro-parameters to a mix design (paper §3, DESIGN "Parameters from
// material data"): stiffness from the wave speeds, refined by elastic virtual tests; bonding
// range chosen so the target f'c/f_t is reachable; strain limit β and cohesion C fitted with
// NLopt to the virtual compression and tension strengths. docs/calibration.md explains it.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/elastic.hpp"
#include "calibrate/lab_test.hpp"
#include "solver/material.hpp"

namespace mdem::calibrate {
class LabJournal;
}

namespace mdem::calibrate {

// What the fit should honour when f'c/f_t is out of reach: both (least squares in log error),
// or one strength exactly and the other as near as the model allows.
enum class Priority : uint8_t { both, compressive, tensile };
const char* priority_name(Priority p);

// A mix design (SI units) and the choices of the virtual lab.
struct Mix {
  std::string name;
  double youngs_modulus = 0.0;        // E [Pa]
  double poisson_ratio = 0.2;         // ν
  double density = 2400.0;            // ρ [kg/m3]
  double compressive_strength = 0.0;  // f'c [Pa]; 0: tension only (steel: f_t is the yield strength)
  double tensile_strength = 0.0;      // f_t [Pa]
  bool tensile_from_eurocode = false; // f_t was defaulted to f_ctm = 0.30·(f'c − 8 MPa)^(2/3)
  // ε_c1 [-]: reported against, and fitted with the pore-springs' compressive curve when
  // CalibrationOptions::fit_strain_at_peak (docs/calibration.md, "Strain at peak"); 0: none.
  // mix.yaml defaults it to EC2's 0.7·f_cm^0.31 ‰.
  double strain_at_peak = 0.0;
  bool strain_at_peak_from_eurocode = false;
  // G_f [J/m²] of the softening pore-springs (0: the paper's one-step break); fitted to the
  // tension test's tail. fib Model Code 2010 when the mix does not give it.
  double fracture_energy = 0.0;
  bool fracture_energy_from_fib = false;
  SpecimenGeometry specimen;          // virtual specimen and gravel sizes
  std::vector<uint64_t> seeds = {1, 2, 3, 4, 5};
  PlaneMode plane = PlaneMode::plane_stress;
  std::optional<double> alpha;        // bonding range; chosen by the calibrator when absent
  std::optional<double> shear_ratio;  // ks/kn; refined to match ν when absent
  double pore_share = 0.8;            // w = k_pore / (k_pore + k_contact)
  double pore_friction = 0.5;         // μ of eq. 7
  double contact_friction = 0.5;      // μ_c of element springs
  // Dashpots on every spring, a fraction of critical (Material::dashpot_ratio). Part of the
  // calibrated material: they damp the particle-scale ringing after each crack, which makes the
  // peak insensitive to the loading rate and to tiny parameter changes (docs/calibration.md).
  double dashpot_ratio = 0.5;
  Priority priority = Priority::both;
};

// fib Model Code 2010 eq. 5.1-9: G_F = 73·f_cm^0.18 N/m, f_cm in MPa [J/m²].
double fib_fracture_energy(double compressive_strength);

// Eurocode 2 table 3.1 mean tensile strength from the mean compressive strength:
// f_ctm = 0.30·f_ck^(2/3) with f_ck = f_cm − 8 MPa (classes up to C50/60) [Pa].
double eurocode_tensile_strength(double compressive_strength);

// Eurocode 2 table 3.1 strain at peak stress: ε_c1 = 0.7·f_cm^0.31 ‰ (f_cm in MPa), at most 2.8 ‰.
double eurocode_strain_at_peak(double compressive_strength);

struct CalibrationOptions {
  int threads = 1;                   // virtual tests in parallel (results do not depend on it)
  double strength_tolerance = 0.03;  // f'c and f_t within 3% of the target
  double modulus_tolerance = 0.05;   // E within 5%
  int max_evaluations = 40;          // NLopt budget for the strength fit
  std::string algorithm = "LN_BOBYQA";
  // Loading rate as bar-wave transits of the specimen before the peak (docs/calibration.md,
  // "Quasi-static"): halving the rate from these changes the mean peak by less than 2%.
  double transits_compression = 160.0;
  double transits_tension = 80.0;
  double transits_elastic = 40.0;    // elastic stage (no cracking, rate hardly matters)
  bool rate_check = true;            // re-run every seed at half the rate and report the peak change
  // Fit the crack factor so that the tension tests' work of fracture is the mix's G_f within
  // this tolerance (up to 3 rounds of tail tests); off: u_f from G_f with factor 1, not measured.
  bool fit_fracture_energy = true;
  double fracture_energy_tolerance = 0.10;
  // Fit the compressive curve of the pore-springs (Material::compression_peak_strain, _shape) and
  // κ so that the compression test peaks at the mix's strain_at_peak within this tolerance, with
  // f'c, f_t and E kept within theirs (stage 6, docs/calibration.md "Strain at peak"); it runs
  // for a mix with a strain_at_peak target. Off: linear in compression, ε_c1 reported only.
  bool fit_strain_at_peak = true;
  double strain_at_peak_tolerance = 0.10;
  int strain_at_peak_evaluations = 14;  // budget of stage 6
  double start_cohesion_ratio = 0.0; // NLopt's start for κ; 0: interpolated between the probes
  std::function<void(const std::string&)> progress;  // one line per stage / evaluation
  // Finished virtual tests are journalled here and recalled on a rerun (journal.hpp); may be null.
  LabJournal* journal = nullptr;
};

struct Stats {
  double mean = 0.0, std = 0.0;  // std: sample standard deviation over seeds (0 for one seed)
};

struct SeedTests {
  uint64_t seed = 0;
  LabResult compression, tension;
};

// Means over the seeds, converted from the sheet to the mix's plane mode.
struct Measured {
  Stats youngs_modulus, poisson_ratio, compressive_strength, tensile_strength, strain_at_peak;
  Stats tensile_modulus;  // secant E of the tension test (contacts do not act in tension)
  Stats fracture_energy;  // work of fracture of the tension tests run to their tail (0: not measured)
};

struct ElasticStage {
  WaveSpeeds waves;
  CompositeStiffness lattice;       // composite stiffness at the measured bond density
  BondDensity bond_density;         // S at the chosen α, mean over the seeds
  double effective_density = 0.0;   // w·S_bonds + (1 − w)/2·S_touching
  double shear_ratio = 0.0;         // final ks/kn (both parts)
  double shear_ratio_lattice = 0.0; // ks/kn from the wave speeds
  double stiffness_scale = 1.0;     // final factor on kn (elastic stage × fit correction)
  double poisson_elastic = 0.0;     // ν the elastic virtual test measured at the final ks/kn
  int iterations = 0;
};

// f'c/f_t the model reached at one bonding range, at two cohesion ratios κ = C/(k_n,p(β − 1)d):
// 1 and 10, or a bound (0.1, 100) of the fit when the target lies beyond. f'c/f_t rises with κ,
// so when the bound was probed, low/high is what the model can reach at this α.
struct RatioRange {
  double alpha = 0.0, low = 0.0, high = 0.0;
  double kappa_low = 0.0, kappa_high = 0.0;
};

struct Calibration {
  Mix mix;
  solver::Material material;        // specimen division, at the mix's thickness and gravel size
  double thickness = 0.0, mean_diameter = 0.0, min_diameter = 0.0, max_diameter = 0.0;
  double packing_fraction = 0.0;
  double strain_limit = 0.0;        // β − 1
  double cohesion_ratio = 0.0;      // C / (k_n,p (β − 1) d)
  double crack_factor = 1.0;        // a of calibrate::softening_opening
  double compression_peak_strain = 0.0;  // ε_p of the pore-springs' compressive curve (0: linear)
  ElasticStage elastic;
  std::vector<RatioRange> ratio_ranges;
  Measured measured;
  std::vector<SeedTests> tests;     // final virtual tests, one per seed
  std::string algorithm;
  int evaluations = 0;              // strength evaluations (each: all seeds, both tests) incl. probes
  int fit_evaluations = 0;          // of which NLopt's
  int simulations = 0;              // virtual tests run in all
  int64_t recalled = 0;             // of which recalled from the journal of an interrupted run
  double wall_time = 0.0;           // [s]
  double objective = 0.0;           // final sum of squared log errors
  bool reached = false;             // all targets within tolerance
  std::string note;                 // what was not reached, and the reachable range
  bool tension_only = false;        // no compressive target (steel)
  // |Δ mean peak| / mean peak on halving the rate, and the largest change of one seed's peak.
  double rate_change_compression = 0.0, rate_change_tension = 0.0;
  double rate_change_seed_max = 0.0;
  std::vector<std::string> log;     // the stages, as printed
};

// Throws std::invalid_argument for an inconsistent mix (the app validates files first);
// structures' InputError for a specimen the gravel does not fit.
Calibration calibrate(const Mix& mix, const CalibrationOptions& options);

// One strength evaluation: compression and tension on every specimen (parallel over tests).
struct Evaluation {
  std::vector<SeedTests> tests;
  Measured measured;  // sheet values converted to the plane mode
  int simulations = 0;
};
Evaluation evaluate(const std::vector<LabSpecimen>& specimens, const solver::Material& material, const Mix& mix,
                    const CalibrationOptions& options, double rate_factor = 1.0);

// Tension tests run on into their softening tail (to 2% of the peak) on every specimen, at the
// rate of evaluate()'s: each one's work of fracture per ligament area (LabResult::
// fracture_energy) and the stats over those that reached the tail (docs/calibration.md).
struct FractureEnergy {
  Stats energy;  // [J/m²]; mean 0 when no test reached its tail
  int reached = 0;
  std::vector<LabResult> tests;
};
FractureEnergy measure_fracture_energy(const std::vector<LabSpecimen>& specimens, const solver::Material& material,
                                       const Mix& mix, const CalibrationOptions& options);

// The virtual specimens of a mix, one per seed (in parallel).
std::vector<LabSpecimen> make_specimens(const Mix& mix, int threads = 1);

// The wave-speed input the calibrator uses for a mix on its specimens at bonding range alpha:
// E, ν, ρ, t, the mean diameter, packing fraction and effective bond density (interior window,
// mean over the specimens), the mix's pore share, friction and dashpots. Strength fields and
// the shear ratio keep ElasticInput's defaults.
ElasticInput calibration_input(const Mix& mix, const std::vector<LabSpecimen>& specimens, double alpha);

// Mean and sample standard deviation.
Stats stats(const std::vector<double>& v);

}  // namespace mdem::calibrate
