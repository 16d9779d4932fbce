// material.yaml: the micro-parameters `mdem calibrate` derives and `mdem run` uses
// (docs/input-format.md, "material.yaml").
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "calibrate/calibrate.hpp"
#include "solver/material.hpp"

namespace mdem::app {

// One set of engineering properties (SI: Pa, -, Pa, Pa), with seed-to-seed scatter when measured.
struct MaterialProperties {
  double youngs_modulus = 0.0, poisson_ratio = 0.0, compressive_strength = 0.0, tensile_strength = 0.0;
  double strain_at_peak = 0.0;  // 0: not given / not measured
  double youngs_modulus_std = 0.0, poisson_ratio_std = 0.0, compressive_strength_std = 0.0,
         tensile_strength_std = 0.0;
  double strain_at_peak_std = 0.0;
  double fracture_energy = 0.0, fracture_energy_std = 0.0;  // G_f [J/m²] (0: not given / not measured)
  double tensile_modulus = 0.0;  // measured only: secant E of the tension test (0: not measured)
};

struct FitRecord {
  std::string algorithm;
  int evaluations = 0;
  double wall_time = 0.0;  // s
  double objective = 0.0;
  std::string note;        // e.g. what the model could not reach
  bool reached = true;     // all targets within tolerance
  int fit_evaluations = 0; // of `evaluations`, those NLopt asked for
  int simulations = 0;     // virtual tests run in all
  int threads = 1;
  double strength_tolerance = 0.03, modulus_tolerance = 0.05;
  double reachable_ratio_low = 0.0, reachable_ratio_high = 0.0;  // f'c/f_t range found (0: not explored)
  double rate_change_compression = 0.0, rate_change_tension = 0.0;  // |Δ mean peak| on halving the rate
};

// How the micro-parameters were derived (docs/calibration.md); informational, read back as written.
struct Derivation {
  double vp = 0.0, vs = 0.0;         // wave speeds [m/s]
  double bond_density = 0.0;         // effective S = w·S_bonds + (1 − w)·S_touching
  double pore_share = 0.0;           // w
  double shear_ratio = 0.0;          // ks/kn
  double stiffness_scale = 0.0;      // on the wave-speed springs
  double strain_limit = 0.0;         // β − 1
  double cohesion_ratio = 0.0;       // C / (k_n,p (β − 1) d)
  double crack_factor = 0.0;         // a of calibrate::softening_opening (0: no softening)
};

struct MaterialFile {
  std::string name;                // e.g. "C30/37"
  solver::Material micro;          // at the calibration thickness and particle size
  double thickness = 0.1;          // [m] the virtual specimen's out-of-plane thickness
  double mean_diameter = 0.0;      // [m] particle size calibrated at (0: size-independent input)
  double min_diameter = 0.0, max_diameter = 0.0;
  std::string packing = "random";  // packing calibrated on
  std::string plane = "plane_stress";
  double specimen_width = 0.0, specimen_height = 0.0;  // [m] virtual specimen (0: unknown)
  std::vector<uint64_t> seeds;
  std::optional<Derivation> derivation;
  std::optional<MaterialProperties> target, measured;
  std::optional<FitRecord> fit;
  std::vector<std::string> curves;  // files with the virtual test curves (CSV / .h5), relative paths
};

// What the calibration was asked for, beside its result.
struct CalibrationRecord {
  int threads = 1;
  double strength_tolerance = 0.03, modulus_tolerance = 0.05;
};

class Node;
// The micro-parameters block (material.yaml `micro:`, or a scenario's inline material). With
// all_required, alpha, beta, cohesion and the frictions must be given (a calibration writes
// them); without, they default to solver::Material's values.
solver::Material read_micro(const Node& micro, bool all_required);

// Reads a material.yaml; errors are mdem::InputError with file:line:column.
MaterialFile load_material_file(const std::string& path);
// Writes it atomically (temporary name, then rename).
void write_material_file(const std::string& path, const MaterialFile& m);

// The material for a structure of another thickness and particle size. In 2D every spring
// and the cohesion scale with the thickness t; the cohesion (a force across a pore of width
// ~ d) scales with the particle diameter d too. Strength of bonded-particle models still
// depends on resolution, so a size change is reported in `warnings`.
solver::Material material_for(const MaterialFile& m, double thickness, double mean_diameter,
                              std::vector<std::string>* warnings);
// The same for a structure packed as `packing` ("triangular" or "random"). A triangular lattice
// of touching discs gets its springs from the target E and ν by the exact lattice relations
// (docs/calibration.md) and packing fraction π/(2√3); β, the cohesion ratio and the friction
// carry over, and a warning says that strength was calibrated on another packing. The scenario
// reader refuses a material on another packing kind unless --allow-uncalibrated (or it is steel);
// only then does this adapt one (docs/input-format.md, "Packing").
solver::Material material_for(const MaterialFile& m, double thickness, double mean_diameter,
                              const std::string& packing, std::vector<std::string>* warnings);

// The material file of a calibration; `curves` as given (paths relative to the file).
MaterialFile material_file_from(const calibrate::Calibration& c, const CalibrationRecord& run,
                                std::vector<std::string> curves);

}  // namespace mdem::app
