// The state behind Simulation, shared by the files that implement it (simulation.cpp:
// the step; checkpoint.cpp: saving and restoring it). Not part of the public API.
#pragma once
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "solver/laws/pore_spring.hpp"
#include "solver/neighbours.hpp"
#include "solver/simulation.hpp"
#include "solver/thread_shares.hpp"

namespace mdem::solver {

// The ground motion of one step, the same for every support disc.
struct SupportStep {
  double t_next = 0.0, ux = 0.0, uz = 0.0, vx = 0.0, vz = 0.0;
};

struct Simulation::Impl {
  Model model;  // as given, but for the per-disc geometry, which setup() moves into d
  uint64_t fingerprint = 0;  // of the model as given (model_fingerprint), for checkpoints
  Discs d;
  Bonds b;
  Contacts c;
  PairTable table;
  CellGrid grid;
  Incidence pair_inc;  // per disc, the Verlet pairs (bonds included) in which it is the j
  TimeStepChoice dt_choice;
  double dt = 0.0, time = 0.0, skin = 0.0;
  double ref_rounding = 0.0;  // bound of the float rounding of x_ref, z_ref [m]
  int64_t steps = 0, rebuilds = 0;
  double interactions = 0.0;  // running sum of bonds + touching contacts per step
  int threads = 1;
  ThreadShares shares;  // each thread's discs in the step's loops
  double gravity = 0.0, damping_c = 0.0;
  std::vector<CrackEvent> cracks;
  std::vector<LostDisc> lost;
  void lose(int64_t k);
  std::vector<std::array<int64_t, 2>> division_cracks;
  int64_t cracks_tension = 0, cracks_shear = 0;
  // Bonds broken in this step: a buffer of fixed size that the pair loop fills without locks,
  // and an overflow list (locked, allocating) for the rare step that breaks more.
  struct BrokenBond {
    int32_t bond, i, j;
  };
  std::vector<BrokenBond> break_buffer;
  std::vector<BrokenBond> break_overflow;
  std::atomic<int64_t> break_count{0};  // bonds broken since t = 0
  void size_break_buffer() { break_buffer.assign(std::min<std::size_t>(b.size(), 64 + b.size() / 128), {}); }
  std::string instability;
  int ground_group = 0, platen_top = 0, platen_bottom = 0;
  // Discs whose displacement the series report, with their initial position.
  struct ReferenceDisc {
    int32_t disc = -1;
    double x0 = 0.0, z0 = 0.0;
  };
  std::vector<ReferenceDisc> top_discs, left_discs, right_discs;
  ReferenceDisc platen_top_disc, platen_bottom_disc;
  // The actuator (Loads::actuator): its division's discs, their mass, the force it applies this
  // step (computed by one thread before the pair loop, read by every thread's gather).
  std::vector<int32_t> actuator_discs;
  int32_t actuator_division = -1;
  double actuator_mass = 0.0, actuator_x0 = 0.0, actuator_z0 = 0.0;
  double actuator_fx = 0.0, actuator_fz = 0.0;
  void actuator_force();  // sets actuator_fx, actuator_fz from the current positions and velocities
  double actuator_target(double t) const;
  std::vector<int32_t> support_discs;  // discs with prescribed motion, in index order
  std::vector<std::array<double, 2>> support_origin;  // their initial positions
  double initial_mass_height = 0.0;   // Σ m·z of the free discs at t = 0
  double width0 = 1.0;
  double box_xmin = 0, box_xmax = 0, box_zmin = 0, box_zmax = 0;

  void setup();
  void create_bonds();
  void rebuild_contacts();
  // Positions and velocities of the supports at t_next, prescribed (not integrated).
  SupportStep support_step(double t_now, double t_next) const;
  void prescribe_support(std::size_t s, const SupportStep& st);  // support_discs[s]
  void prescribe_supports(double t_now, double t_next);
  // Forces of the current positions; with second_half_kick, also the step's closing half kick.
  // Returns the largest step_fraction after that kick (0 without it).
  double compute_forces(bool second_half_kick);
  // compute_forces in parts: force_pass is one thread's share, called by every thread of a
  // parallel region (it has a barrier inside); finish_forces then runs once, outside it.
  void force_pass(int thread, int team, bool second_half_kick, int64_t broken_before, int64_t& touching,
                  double& worst);
  void finish_forces(int64_t broken_before, int64_t touching);
  // The spring of bond `bond`, the pair (i, j) of pair-table row `row`, at the current positions
  // (laws::pore_spring with no slip this instant; its state is the one the force pass left), and
  // its normal force (bond_normal_forces).
  laws::PoreSpringResult bond_spring(int32_t bond, int32_t i, int32_t j, uint16_t row) const;
  double bond_distance(int32_t i, int32_t j) const;
  double bond_normal_force(int32_t bond, int32_t i, int32_t j, uint16_t row) const;
  double bond_bar_force(int32_t bond, int32_t i, int32_t j, uint16_t row) const;  // the bar beside it (laws/steel_bar.hpp)
  // worst: the largest step_fraction of this step, reduced in the last kick.
  bool watchdog(double worst);
  // How far disc k moves in one step, in radii; 1e300 for a non-finite state. A disc with
  // no spring or contact cannot be unstable (free flight), so it counts only if it has one.
  double step_fraction(int64_t k) const {
    if (!std::isfinite(d.kin[k].x) || !std::isfinite(d.kin[k].z) || !std::isfinite(d.kin[k].vx) || !std::isfinite(d.kin[k].vz))
      return 1e300;
    const bool connected = pair_inc.offset[k + 1] > pair_inc.offset[k] || c.first[k + 1] > c.first[k];
    if (!connected) return 0.0;
    return std::max(std::abs(d.kin[k].vx), std::abs(d.kin[k].vz)) * dt / d.kin[k].radius;
  }
  double ground_acc_x(double t) const {
    return model.loads.ground.x.empty() ? 0.0 : model.loads.ground.x.acc_at(t);
  }
};

}  // namespace mdem::solver
