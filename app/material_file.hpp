// material.yaml: the micro-parameters `mdem calibrate` derives and `mdem run` uses
// (docs/input-format.md, "material.yaml").
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "solver/material.hpp"

namespace mdem::app {

// One set of engineering properties (SI: Pa, -, Pa, Pa), with seed-to-seed scatter when measured.
struct MaterialProperties {
  double youngs_modulus = 0.0, poisson_ratio = 0.0, compressive_strength = 0.0, tensile_strength = 0.0;
  double strain_at_peak = 0.0;  // 0: not given / not measured
  double youngs_modulus_std = 0.0, poisson_ratio_std = 0.0, compressive_strength_std = 0.0,
         tensile_strength_std = 0.0;
};

struct FitRecord {
  std::string algorithm;
  int evaluations = 0;
  double wall_time = 0.0;  // s
  double objective = 0.0;
  std::string note;        // e.g. what the model could not reach
};

struct MaterialFile {
  std::string name;                // e.g. "C30/37"
  solver::Material micro;          // at the calibration thickness and particle size
  double thickness = 0.1;          // [m] the virtual specimen's out-of-plane thickness
  double mean_diameter = 0.0;      // [m] particle size calibrated at (0: size-independent input)
  double min_diameter = 0.0, max_diameter = 0.0;
  std::string packing = "random";  // packing calibrated on
  std::optional<MaterialProperties> target, measured;
  std::optional<FitRecord> fit;
  std::vector<std::string> curves;  // files with the virtual test curves (CSV / .h5), relative paths
};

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

}  // namespace mdem::app
