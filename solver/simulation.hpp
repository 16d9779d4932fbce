// The MDEM time loop (paper Fig. 3): forces of contacts and pore-springs, loads, explicit
// central-difference integration of eq. 1–2. This is the narrow API calibrate/ and app/ use.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "solver/model.hpp"
#include "solver/pair_params.hpp"
#include "solver/state.hpp"

namespace mdem::solver {

struct CrackEvent {
  double time;
  int32_t bond;
  uint8_t cause;  // BondState value: 1 tension, 2 shear
  double x, z;    // bond midpoint
  int32_t i, j;   // the bond's discs
};

// A free disc that left the model's bounds (a fragment flung or fallen off the structure and
// its ground): frozen where it was found, out of reach of everything (Simulation::Impl::watchdog).
struct LostDisc {
  double time;  // when the watchdog found it outside [s]
  int32_t disc;
  double x, z;  // where it stays [m]
};

// Quantities of /series in run.h5 at the current time.
struct Observables {
  double time = 0.0;
  double ground_acceleration = 0.0, ground_displacement = 0.0;
  double base_shear = 0.0, top_displacement = 0.0;
  double base_vertical = 0.0;  // downward force the structure exerts on the ground supports [N]
  // The actuator (Loads::actuator): its horizontal force on the cap [N] and the cap's mean
  // horizontal displacement from its start [m]; 0 without one.
  double actuator_force = 0.0, actuator_displacement = 0.0;
  double actuator_power = 0.0;  // what it and the axial force put in [W]
  double kinetic_energy = 0.0, strain_energy = 0.0;
  double fracture_work = 0.0;  // energy the pore-springs have dissipated by cracking [J]
  double crushing_work = 0.0;  // energy the pore-springs have dissipated by crushing [J]
  int64_t cracks_tension = 0, cracks_shear = 0;
  double platen_force = 0.0, platen_displacement = 0.0, lateral_strain = 0.0;
};

// Why Δt is what it is (eq. 11 or the spring–mass limit).
struct TimeStepChoice {
  double dt = 0.0;
  double eq11 = 0.0;         // 0.5 · D_min / V_p
  double spring_mass = 0.0;  // safety · min_i sqrt(m_i / Σ k)
  std::string criterion;
};

// Limits of the compact per-disc and per-pair indices.
inline constexpr std::size_t kMaxDivisions = 181;      // D² pair-table rows fit 15 bits
inline constexpr std::size_t kMaxSupportGroups = 255;  // one byte per disc

class Simulation {
 public:
  explicit Simulation(Model model);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One time step. Returns false once the run is unstable (see instability()); then it does nothing.
  bool step();
  // Threads for the steps from now on (at least 1). The results do not depend on it, so a run
  // may change it at any step (solver/threads.hpp).
  void set_threads(int threads);
  int threads() const;

  double time() const;
  int64_t steps() const;
  double dt() const;
  const TimeStepChoice& time_step() const;
  // The model as given, except its per-disc geometry (assembly x, z, radius, division,
  // support), which the simulation holds in discs() (kin, division, support).
  const Model& model() const;
  const Discs& discs() const;
  const Bonds& bonds() const;
  const Contacts& contacts() const;
  const PairTable& pair_table() const;
  const std::vector<CrackEvent>& cracks() const;
  // Free discs that left the model's bounds, in the order found (frozen there; see LostDisc).
  const std::vector<LostDisc>& lost_discs() const;
  // Cracks per division and cause: [division][0 tension, 1 shear].
  const std::vector<std::array<int64_t, 2>>& division_cracks() const;
  Observables observe() const;
  // Non-empty once the watchdog stopped the run: step, disc, position and probable cause.
  const std::string& instability() const;
  // The discs (i, j) of every bond, in bond order (from the Verlet list, which holds them).
  std::vector<std::array<int32_t, 2>> bond_ends() const;
  // Spring force of every bond now, into out[bond]: N, tension positive, 0 for a crack in
  // tension (eq. 6).
  void bond_normal_forces(std::vector<double>& out) const;
  // Power the actuator (Loads::actuator) and its axial force put into the structure now [W]; 0 without one.
  double actuator_power() const;
  // Height of the actuator's division's centre of mass at t = 0 [m] (drift = displacement / it); 0 without one.
  double actuator_height() const;
  // Element-spring force of Verlet pair q (whose i is i) now: N, compression positive, 0 when apart.
  double contact_normal_force(std::size_t q, int32_t i) const;
  // Verlet pairs whose discs overlap now (element springs acting).
  int64_t touching_contacts() const;
  // Mean number of bonds + touching contacts evaluated per step so far.
  double mean_interactions() const;
  int64_t neighbour_rebuilds() const;
  // Σ m·z of the free discs at t = 0 [kg·m]: gravity has done g·(this − Σ m·z now) of work.
  double initial_mass_height() const;
  // Every disc's initial position; only before the first step (they are not kept after).
  std::vector<std::array<double, 2>> initial_positions() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  // solver/checkpoint.cpp saves and restores the whole state (resume is bit-identical).
  friend struct CheckpointAccess;
};

// Δt from eq. 11 (halved, as the rotational mode is faster than the P-wave) and the
// spring–mass limit, whichever is smaller.
TimeStepChoice choose_time_step(const Discs& d, const Bonds& b, const Contacts& c, const PairTable& t,
                                const Settings& s);

}  // namespace mdem::solver
