// Virtual lab tests on the solver (paper §4(1), Fig. 4): uniaxial compression and direct
// tension of a specimen between constant-rate platens; stress–strain curve, peak, strain at
// peak, secant E between 10% and 40% of the peak, Poisson's ratio from the lateral strain.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "solver/assembly.hpp"
#include "solver/material.hpp"
#include "structures/packing.hpp"

namespace mdem::calibrate {

enum class LabTestKind : uint8_t { compression, tension };
const char* lab_test_name(LabTestKind k);

// The virtual specimen: a random packing of the gravel sizes (or a triangular lattice of one
// diameter) in width × height, thickness t.
struct SpecimenGeometry {
  double width = 0.100;      // [m]
  double height = 0.200;     // [m]
  double thickness = 0.100;  // [m]
  bool triangular = false;   // lattice of `diameter` instead of a random packing of `sizes`
  double diameter = 0.0;     // [m] lattice diameter
  structures::SizeDistribution sizes = structures::SizeDistribution::uniform(0.005, 0.010);
};

// A specimen ready for testing. Design note: the platens of structures::make_specimen are
// bonded to the packing, but a random packing's top face stays up to a few mm short of the top
// platen, so the top joint gets (almost) no pore-springs. The lab specimen therefore grips the
// packing itself: the discs whose centres lie within one largest diameter of the top and of
// the bottom face join the support groups "platen_top" and "platen_bottom" (glued platens,
// also for tension). The free length between the grips is `height`.
struct LabSpecimen {
  solver::Assembly assembly;
  double width = 0.0;             // [m] (stress = force / (width · t))
  double height = 0.0;            // [m] free length between the grips (platen strain = Δ / height)
  double packing_fraction = 0.0;  // measured over the specimen's interior
  double mean_diameter = 0.0;     // [m] number mean of the discs actually placed
  double min_diameter = 0.0, max_diameter = 0.0;
  int64_t free_discs = 0;
  uint64_t seed = 0;
};

LabSpecimen make_lab_specimen(const SpecimenGeometry& g, uint64_t seed);

struct LabSettings {
  double strain_rate = 0.0;      // platen strain rate [1/s] (> 0; quasi_static_strain_rate())
  double sample_strain = 0.0;    // strain between curve samples; 0: strain_rate·dt·20
  double max_strain = 0.02;      // stop at this strain whatever happens
  double stop_fraction = 0.8;    // stop once past the peak and the stress falls below this × peak
  double stop_strain = 2.0;      // ... or once the strain exceeds this × the strain at the peak so far
  double dashpot_ratio = 0.0;    // at least this dashpot ratio during the test (the material's if larger)
  // > 0: after the peak, go on until the stress falls below this × peak (the softening tail,
  // for the fracture energy) instead of stopping at stop_fraction / stop_strain.
  double tail_fraction = 0.0;
  int threads = 1;               // solver threads per test (1 when tests run in parallel)
};

// A strain rate at which the platens reach `peak_strain` after `transits` P-wave transits
// of the specimen height: ε̇ = ε_peak·V_p / (transits·H).
double quasi_static_strain_rate(double peak_strain, double height, double vp, double transits);

struct LabCurve {
  std::vector<double> time;            // [s]
  std::vector<double> strain;          // axial (platens), positive in the loading direction [-]
  std::vector<double> gauge_strain;    // axial over the middle half, same sign [-]
  std::vector<double> stress;          // axial, positive in the loading direction [Pa]
  std::vector<double> lateral_strain;  // expansion positive [-]
  std::vector<int64_t> cracks_tension, cracks_shear;
};

struct LabResult {
  LabTestKind kind = LabTestKind::compression;
  double peak_stress = 0.0;        // [Pa]
  double strain_at_peak = 0.0;     // platen strain at the peak [-]
  // Secant 10%–40% of the peak, as the sheet measures it [Pa], with the axial strain of a gauge
  // over the middle half of the specimen (as a compressometer, ASTM C469), away from the grips.
  double youngs_modulus = 0.0;
  double poisson_ratio = 0.0;      // Δ lateral / Δ gauge strain over the same range (sheet)
  bool peak_passed = false;        // the stress fell below stop_fraction × peak, or the strain passed stop_strain × ε_peak
  // With LabSettings::tail_fraction: the stress fell below it × peak, and the work of fracture
  // per ligament area, G_f = ∫σ dΔ over the whole curve (RILEM TC 50-FMC: the area under the
  // load–displacement curve over the ligament; Δ = platen displacement) [J/m²]; 0 otherwise.
  bool tail_reached = false;
  double fracture_energy = 0.0;
  int64_t steps = 0;
  double dt = 0.0;
  int64_t discs = 0, bonds = 0;
  int64_t cracks_tension = 0, cracks_shear = 0;
  double wall_time = 0.0;          // [s]
  std::string failure;             // instability message, empty when the run was stable
  LabCurve curve;
};

// Runs one test. `material` is the specimen's; the platens get the same one, so the bonded
// platen joint has the specimen's parameters. The platens move apart or together at ±ε̇·H/2
// each; gravity is off.
LabResult run_lab_test(const LabSpecimen& specimen, const solver::Material& material, LabTestKind kind,
                       const LabSettings& settings);

// Peak, secant modulus and Poisson's ratio of a curve (used by run_lab_test).
void analyse_curve(LabResult& r);

}  // namespace mdem::calibrate
