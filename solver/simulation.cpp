// The MDEM step (paper Fig. 3), written out:
//   half kick → drift (supports follow their prescribed motion) → neighbour update if a disc
//   moved more than half the skin → forces per Verlet pair (its pore-spring and its element
//   spring in one pass) → gather per disc in a fixed order + gravity + body load → half kick
//   → watchdog → crack log.
// Per-pair results are gathered per disc in a fixed order, so the sums are bit-identical for
// any thread count. A step allocates only when it rebuilds the Verlet list (the new list
// exactly sized, the old one freed: memory over reuse) or breaks more bonds at once than the
// break buffer holds.
#include "solver/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "solver/checkpoint.hpp"
#include "solver/laws/contact_spring.hpp"
#include "solver/laws/motion.hpp"
#include "solver/laws/pore_spring.hpp"
#include "solver/laws/steel_bar.hpp"
#include "solver/laws/relative_motion.hpp"
#include "solver/neighbours.hpp"
#include "solver/simulation_impl.hpp"

namespace mdem::solver {

namespace {

int group_named(const Assembly& a, const std::string& name) {
  for (std::size_t k = 0; k < a.support_names.size(); ++k)
    if (a.support_names[k] == name) return static_cast<int>(k + 1);
  return 0;
}

}  // namespace

void Simulation::Impl::setup() {
  const Assembly& a = model.assembly;
  const std::size_t n = a.size();
  const double t = a.thickness;
  threads = std::max(1, model.settings.threads);
  shares.reset(static_cast<int64_t>(n), threads);
  gravity = model.loads.gravity;
  damping_c = laws::mass_damping_rate(model.settings.damping_ratio, model.settings.damping_frequency);

  // The per-disc geometry moves into d (kin, division, support); the model keeps
  // its names, joints, materials and loads. Its fingerprint is taken first, for checkpoints.
  fingerprint = model_fingerprint(model);
  if (a.division_names.size() > kMaxDivisions || a.support_names.size() > kMaxSupportGroups)
    throw std::invalid_argument("a model has at most " + std::to_string(kMaxDivisions) + " divisions and " +
                                std::to_string(kMaxSupportGroups) + " support groups");
  d.division.resize(n); d.support.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (a.division[k] < 0 || static_cast<std::size_t>(a.division[k]) >= a.division_names.size() || a.support[k] < 0 ||
        static_cast<std::size_t>(a.support[k]) > a.support_names.size())
      throw std::invalid_argument("disc " + std::to_string(k) + " names a division or support group that does not exist");
    d.division[k] = static_cast<uint16_t>(a.division[k]);
    d.support[k] = static_cast<uint8_t>(a.support[k]);
  }
  d.x_ref.assign(a.x.begin(), a.x.end()); d.z_ref.assign(a.z.begin(), a.z.end());
  d.phi.assign(n, 0.0);
  d.fx.assign(n, 0.0); d.fz.assign(n, 0.0); d.moment.assign(n, 0.0);
  d.mass.resize(n); d.inv_inertia.resize(n); d.kin.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Material& m = model.materials[static_cast<std::size_t>(a.division[k])];
    const double r = a.radius[k];
    d.mass[k] = disc_mass(m, r, t);
    if (k < model.added_mass.size()) d.mass[k] += model.added_mass[k];
    const bool free = a.support[k] == 0;
    d.inv_inertia[k] = free ? 2.0 / (d.mass[k] * r * r) : 0.0;
    d.kin[k] = {a.x[k], a.z[k], 0.0, 0.0, 0.0, r};
  }
  {  // freed before the bonds and the Verlet list are built, so they are not in the peak
    Assembly& geometry = model.assembly;
    std::vector<double>().swap(geometry.x);
    std::vector<double>().swap(geometry.z);
    std::vector<double>().swap(geometry.radius);
    std::vector<int32_t>().swap(geometry.division);
    std::vector<int32_t>().swap(geometry.support);
  }
  // A division whose discs are all supports is a support division (ground, platens).
  std::vector<bool> support_division(a.division_names.size(), true);
  for (std::size_t k = 0; k < n; ++k)
    if (d.support[k] == 0 && !model.materials[d.division[k]].cap) support_division[static_cast<std::size_t>(d.division[k])] = false;
  table = make_pair_table(model.materials, a.joints, support_division);

  double rmin = std::numeric_limits<double>::max(), rmax = 0.0;
  for (const Kinematics& q : d.kin) { rmin = std::min(rmin, q.radius); rmax = std::max(rmax, q.radius); }
  skin = model.settings.skin > 0.0 ? model.settings.skin : 0.2 * rmin;

  create_bonds();
  rebuild_contacts();
  rebuilds = 0;
  dt_choice = choose_time_step(d, b, c, table, model.settings);
  dt = dt_choice.dt;
  division_cracks.assign(a.division_names.size(), {0, 0});
  size_break_buffer();

  ground_group = group_named(a, "ground");
  for (std::size_t k = 0; k < n; ++k) {
    if (d.support[k] == 0) {
      initial_mass_height += d.mass[k] * d.kin[k].z;
    } else {
      support_discs.push_back(static_cast<int32_t>(k));
      support_origin.push_back({d.kin[k].x, d.kin[k].z});
    }
  }
  platen_top = group_named(a, "platen_top");
  platen_bottom = group_named(a, "platen_bottom");

  // The actuator's discs (a division of free discs) and their mass.
  if (model.loads.actuator.division >= 0) {
    const Actuator& act = model.loads.actuator;
    if (static_cast<std::size_t>(act.division) >= a.division_names.size() || act.time.size() != act.target.size() ||
        act.time.empty() || !(act.frequency > 0.0))
      throw std::invalid_argument("actuator: a division that exists, a target history of matching times and a positive frequency");
    double mx = 0.0, mz = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      if (d.support[k] == 0 && d.division[k] == act.division) {
        actuator_discs.push_back(static_cast<int32_t>(k));
        actuator_mass += d.mass[k];
        mx += d.mass[k] * d.kin[k].x;
        mz += d.mass[k] * d.kin[k].z;
      }
    if (actuator_discs.empty()) throw std::invalid_argument("actuator: its division has no free discs");
    actuator_x0 = mx / actuator_mass;
    actuator_z0 = mz / actuator_mass;
    actuator_division = act.division;
  }
  // Reference discs for drift and lateral strain, chosen once from the initial geometry.
  double zmax = -std::numeric_limits<double>::max(), zmin = std::numeric_limits<double>::max();
  double xmin = zmin, xmax = zmax;
  for (std::size_t k = 0; k < n; ++k) {
    if (d.support[k] != 0) continue;
    zmax = std::max(zmax, d.kin[k].z); zmin = std::min(zmin, d.kin[k].z);
    xmin = std::min(xmin, d.kin[k].x); xmax = std::max(xmax, d.kin[k].x);
  }
  const double zlo = zmin + 0.25 * (zmax - zmin), zhi = zmin + 0.75 * (zmax - zmin);
  for (std::size_t k = 0; k < n; ++k) {
    if (d.support[k] != 0) continue;
    const ReferenceDisc here{static_cast<int32_t>(k), d.kin[k].x, d.kin[k].z};
    if (d.kin[k].z > zmax - 1.5 * rmax) top_discs.push_back(here);
    if (d.kin[k].z >= zlo && d.kin[k].z <= zhi) {
      if (d.kin[k].x < xmin + 1.5 * rmax) left_discs.push_back(here);
      if (d.kin[k].x > xmax - 1.5 * rmax) right_discs.push_back(here);
    }
  }
  for (std::size_t s = 0; s < support_discs.size(); ++s) {  // the first disc of each platen
    const int32_t k = support_discs[s];
    const ReferenceDisc here{k, support_origin[s][0], support_origin[s][1]};
    if (platen_top != 0 && d.support[k] == platen_top && platen_top_disc.disc < 0) platen_top_disc = here;
    if (platen_bottom != 0 && d.support[k] == platen_bottom && platen_bottom_disc.disc < 0) platen_bottom_disc = here;
  }
  width0 = std::max(xmax - xmin, 1e-12);
  double bxmin = n == 0 ? 0 : d.kin[0].x, bxmax = bxmin, bzmin = n == 0 ? 0 : d.kin[0].z, bzmax = bzmin;
  for (std::size_t k = 0; k < n; ++k) {
    bxmin = std::min(bxmin, d.kin[k].x); bxmax = std::max(bxmax, d.kin[k].x);
    bzmin = std::min(bzmin, d.kin[k].z); bzmax = std::max(bzmax, d.kin[k].z);
  }
  const double span = std::max({bxmax - bxmin, bzmax - bzmin, 1.0});  // at least 1 m
  const double margin = model.settings.bounds_margin * span;
  box_xmin = bxmin - margin; box_xmax = bxmax + margin;
  box_zmin = bzmin - margin; box_zmax = bzmax + margin;
  // x_ref, z_ref are floats: anywhere inside the box, rounding moves them by less than this,
  // which the skin test takes off the half skin so that no contact can be missed.
  const double extent = std::max({std::abs(box_xmin), std::abs(box_xmax), std::abs(box_zmin), std::abs(box_zmax)});
  ref_rounding = 2.0 * extent * std::ldexp(1.0, -23);

  prescribe_supports(0.0, 0.0);
  compute_forces(false);
}

// Eq. 3–5: a pore-spring between i and j of one division (or across a bonded joint)
// when (r_i + r_j)·α > D_ij,0; its natural length is D_ij,0.
void Simulation::Impl::create_bonds() {
  double alpha_max = 1.0;
  for (const PairParams& p : table.rows) alpha_max = std::max(alpha_max, p.alpha);
  std::vector<int32_t> near_first, near_j;
  grid.pairs_within(d, alpha_max, 0.0, near_first, near_j, threads);
  grid.release();
  const std::size_t n = d.size();
  auto bonds_here = [&](std::size_t i, int32_t j) {
    if (d.support[i] != 0 && d.support[i] == d.support[j]) return false;  // moves as one: never strained
    const PairParams& pp = table.at(d.division[i], d.division[j]);
    if (!pp.bonded) return false;
    const double dx = d.kin[j].x - d.kin[i].x, dz = d.kin[j].z - d.kin[i].z;
    return (d.kin[i].radius + d.kin[j].radius) * pp.alpha > std::sqrt(dx * dx + dz * dz);
  };
  // The first Verlet list holds just the bonds; rebuild_contacts() adds the pairs within reach.
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int32_t p = near_first[i]; p < near_first[i + 1]; ++p) count += bonds_here(i, near_j[p]);
  c = Contacts{};
  c.first.assign(n + 1, 0);
  c.bond_first.assign(n + 1, 0);
  c.j.reserve(count); c.params.reserve(count); c.shear_force.assign(count, 0.0);
  b.rest_length.reserve(count);
  for (std::size_t i = 0; i < n; ++i) {
    for (int32_t p = near_first[i]; p < near_first[i + 1]; ++p) {
      const int32_t j = near_j[p];
      if (!bonds_here(i, j)) continue;
      const double dx = d.kin[j].x - d.kin[i].x, dz = d.kin[j].z - d.kin[i].z;
      c.j.push_back(j);
      c.params.push_back(static_cast<uint16_t>(table.index(d.division[i], d.division[j]) | Contacts::kBonded));
      b.rest_length.push_back(std::sqrt(dx * dx + dz * dz));
    }
    c.first[i + 1] = static_cast<int32_t>(c.j.size());
    c.bond_first[i + 1] = static_cast<int32_t>(b.rest_length.size());
  }
  b.shear_force.assign(count, 0.0);
  b.state.assign(count, static_cast<uint8_t>(BondState::intact));
  b.softening.assign(count, 0.0);
  b.crush.assign(count, 0.0);
  b.bar_plastic.assign(count, 0.0);
  b.bar_shear.assign(count, 0.0);
  b.bar_ruptured.assign(count, 0);
}

// New Verlet list: the pairs within reach now, merged with the bonds, so that every
// pore-spring keeps its pair even after its discs have moved apart. The element springs'
// tangential history is carried over by (i, j) from the old list.
// Memory over reuse: the new list is built in exact-size arrays in three passes over the
// merge, each old array freed as soon as no pass needs it; what is dead between steps (the
// per-pair results, the incidence) is freed first, so the peak stays below the steady state
// (bench/throughput.cpp --skin shows it).
void Simulation::Impl::rebuild_contacts() {
  const std::size_t n = d.size();
  pair_inc = Incidence{};
  std::vector<PairForce>().swap(c.force);
  std::vector<int32_t> near_first, near_j;
  grid.pairs_within(d, 1.0, skin, near_first, near_j, threads);
  grid.release();
  // Two discs of one support group move as one and never need a contact.
  {
    std::size_t w = 0;
    int32_t from = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const int32_t to = near_first[i + 1];
      for (int32_t p = from; p < to; ++p)
        if (d.support[i] == 0 || d.support[i] != d.support[near_j[p]]) near_j[w++] = near_j[p];
      from = to;
      near_first[i + 1] = static_cast<int32_t>(w);
    }
    near_j.resize(w);
  }
  // Per disc i, its pairs within reach merged with its old pairs (both sorted by j): an old
  // pair with a bond stays; one without stays only if still within reach; a new one starts
  // with no history. The old list holds every bond, so no bond loses its pair. Each disc's
  // merge reads and writes only its own pairs, so the threads share the discs freely.
  auto merge = [&](std::size_t i, auto&& emit) {  // emit(j, old pair or −1)
    int32_t o = c.first[i];
    const int32_t o_end = c.first[i + 1];
    for (int32_t p = near_first[i]; p < near_first[i + 1]; ++p) {
      const int32_t j = near_j[p];
      for (; o < o_end && c.j[o] < j; ++o)
        if (c.bonded(o)) emit(c.j[o], o);
      if (o < o_end && c.j[o] == j) emit(j, o++);
      else emit(j, -1);
    }
    for (; o < o_end; ++o)
      if (c.bonded(o)) emit(c.j[o], o);
  };
  const auto discs = static_cast<int64_t>(n);
  Contacts next;
  next.first.assign(n + 1, 0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int64_t i = 0; i < discs; ++i) {
    int32_t count = 0;
    merge(static_cast<std::size_t>(i), [&](int32_t, int32_t) { ++count; });
    next.first[static_cast<std::size_t>(i) + 1] = count;
  }
  std::size_t np = 0;
  for (std::size_t i = 0; i < n; ++i) {
    np += static_cast<std::size_t>(next.first[i + 1]);
    if (np > static_cast<std::size_t>(std::numeric_limits<int32_t>::max()))
      throw std::runtime_error("more than 2^31 Verlet pairs: the model is too large for this build");
    next.first[i + 1] = static_cast<int32_t>(np);
  }
  next.shear_force.resize(np);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int64_t i = 0; i < discs; ++i) {
    int32_t k = next.first[static_cast<std::size_t>(i)];
    merge(static_cast<std::size_t>(i), [&](int32_t, int32_t o) { next.shear_force[k++] = o >= 0 ? c.shear_force[o] : 0.0; });
  }
  std::vector<double>().swap(c.shear_force);
  next.j.resize(np); next.params.resize(np);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int64_t i = 0; i < discs; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    int32_t k = next.first[ii];
    merge(ii, [&](int32_t j, int32_t o) {
      const bool bonded = o >= 0 && c.bonded(static_cast<std::size_t>(o));
      next.j[k] = j;
      next.params[k] = static_cast<uint16_t>(table.index(d.division[ii], d.division[j]) | (bonded ? Contacts::kBonded : 0));
      ++k;
    });
  }
  std::vector<int32_t>().swap(near_first);
  std::vector<int32_t>().swap(near_j);
  next.bond_first = std::move(c.bond_first);  // fixed at t = 0
  c = std::move(next);
  c.force.resize(np);
  build_incidence(n, c.j, pair_inc);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int64_t a = 0; a < discs; ++a) {
    d.x_ref[a] = static_cast<float>(d.kin[a].x);
    d.z_ref[a] = static_cast<float>(d.kin[a].z);
  }
  ++rebuilds;
}

// Supports move as prescribed: their positions are set, not integrated, so they cannot drift.
SupportStep Simulation::Impl::support_step(double t_now, double t_next) const {
  const Loads& L = model.loads;
  const bool ground_moves = L.ground.apply == MotionApply::support;
  SupportStep st;
  st.t_next = t_next;
  st.ux = ground_moves ? L.ground.x.disp_at(t_next) : 0.0;
  st.uz = ground_moves && !L.ground.z.empty() ? L.ground.z.disp_at(t_next) : 0.0;
  const double h = t_next - t_now;
  const double ux0 = ground_moves ? L.ground.x.disp_at(t_now) : 0.0;
  const double uz0 = ground_moves && !L.ground.z.empty() ? L.ground.z.disp_at(t_now) : 0.0;
  if (h > 0.0) { st.vx = (st.ux - ux0) / h; st.vz = (st.uz - uz0) / h; }
  return st;
}

void Simulation::Impl::prescribe_support(std::size_t s, const SupportStep& st) {
  const Loads& L = model.loads;
  const int32_t k = support_discs[s];
  const int g = d.support[k];
  SupportMotion sm;
  if (static_cast<std::size_t>(g) <= L.supports.size()) sm = L.supports[static_cast<std::size_t>(g - 1)];
  else if (g == ground_group) sm.kind = SupportMotion::Kind::ground;
  double px = support_origin[s][0], pz = support_origin[s][1], vx = 0.0, vz = 0.0;
  if (sm.kind == SupportMotion::Kind::ground) {
    px += st.ux; pz += st.uz; vx = st.vx; vz = st.vz;
  } else if (sm.kind == SupportMotion::Kind::constant_velocity) {
    px += sm.vx * st.t_next; pz += sm.vz * st.t_next; vx = sm.vx; vz = sm.vz;
  }
  d.kin[k] = {px, pz, vx, vz, 0.0, d.kin[k].radius};
  d.phi[k] = 0.0;
}

void Simulation::Impl::prescribe_supports(double t_now, double t_next) {
  const SupportStep st = support_step(t_now, t_next);
  for (std::size_t s = 0; s < support_discs.size(); ++s) prescribe_support(s, st);
}

double Simulation::Impl::compute_forces(bool second_half_kick) {
  const int64_t broken_before = break_count.load(std::memory_order_relaxed);
  int64_t touching = 0;
  double worst = 0.0;  // largest step_fraction after the second half kick
#pragma omp parallel num_threads(threads) reduction(+ : touching) reduction(max : worst)
  force_pass(omp_get_thread_num(), omp_get_num_threads(), second_half_kick, broken_before, touching, worst);
  finish_forces(broken_before, touching);
  return worst;
}

// Each thread takes the pairs whose i is in its share of the discs (thread_shares.hpp), then
// gathers those discs; who computes what cannot change a bit of the result.
void Simulation::Impl::force_pass(int thread, int team, bool second_half_kick, int64_t broken_before,
                                  int64_t& touching, double& worst) {
  const double h = dt;
  const Kinematics* K = d.kin.data();
  const double* MS = d.mass.data();
  PairForce* F = c.force.data();
  const PairParams* P = table.rows.data();
  {
    const auto [begin, end] = shares.share(thread, team);
    double started = omp_get_wtime();
    if (thread == 0 && !actuator_discs.empty()) actuator_force();  // read after the barrier below
    // Each Verlet pair: its pore-spring (eq. 3–7, rotation included) if it has one, and its
    // element spring while the discs overlap (Coulomb slip), with their dashpots.
    for (int64_t ii = begin; ii < end; ++ii) {
      const Kinematics& ki = K[ii];
      int32_t next_bond = c.bond_first[ii];
      for (int32_t q = c.first[ii]; q < c.first[ii + 1]; ++q) {
        const int32_t jj = c.j[q];
        const Kinematics& kj = K[jj];
        const uint16_t code = c.params[q];
        const int32_t bond = (code & Contacts::kBonded) ? next_bond++ : -1;
        const double dx = kj.x - ki.x, dz = kj.z - ki.z;
        const double dist2 = dx * dx + dz * dz;
        const double reach = ki.radius + kj.radius;
        const bool overlap = overlapping(ki, kj);
        if (bond < 0 && !overlap) {
          c.shear_force[q] = 0.0;
          F[q] = {0.0f, 0.0f, 0.0f, 0.0f};
          continue;
        }
        const PairParams& p = P[code & ~Contacts::kBonded];
        const laws::PairMotion m = laws::relative_motion(ki, kj, dx, dz, std::sqrt(dist2));
        const double mred = p.dashpot_ratio > 0.0 ? laws::reduced_mass(MS[ii], MS[jj]) : 0.0;
        double fn = 0.0, fs = 0.0;
        if (bond >= 0) {
          const auto state = static_cast<BondState>(b.state[bond]);
          const double crush = p.compression_peak_strain > 0.0 ? b.crush[bond] : 0.0;  // linear springs never crush
          const laws::PoreSpringForce r =
              laws::pore_spring_force(p, m, mred, h, b.rest_length[bond], b.shear_force[bond], state, b.softening[bond], crush);
          b.shear_force[bond] = r.spring.shear;
          if (r.spring.softening != b.softening[bond]) b.softening[bond] = r.spring.softening;
          if (r.spring.crush != crush) b.crush[bond] = r.spring.crush;
          if (r.spring.state != state) {
            b.state[bond] = static_cast<uint8_t>(r.spring.state);
            const auto slot = static_cast<std::size_t>(break_count.fetch_add(1, std::memory_order_relaxed) - broken_before);
            const BrokenBond broken{bond, static_cast<int32_t>(ii), jj};
            if (slot < break_buffer.size()) {
              break_buffer[slot] = broken;
            } else {
#pragma omp critical(mdem_break_overflow)
              break_overflow.push_back(broken);
            }
          }
          fn = r.normal; fs = r.shear;
          if (p.bar_area > 0.0) {  // the steel bar beside the concrete spring
            const laws::BarForce bar = laws::bar_spring_force(p, m.dist, m.vn, m.vt, mred, h, b.rest_length[bond],
                                                              b.bar_shear[bond], b.bar_plastic[bond], b.bar_ruptured[bond] != 0);
            b.bar_plastic[bond] = bar.spring.plastic;
            b.bar_shear[bond] = bar.spring.shear;
            b.bar_ruptured[bond] = bar.spring.ruptured;
            fn += bar.normal;
            fs += bar.shear;
          }
        }
        if (overlap) {
          ++touching;
          const laws::ContactForce r = laws::contact_force(p, m, mred, h, reach - m.dist, c.shear_force[q]);
          c.shear_force[q] = r.spring.shear;
          fn += r.normal; fs += r.shear;
        } else {
          c.shear_force[q] = 0.0;
        }
        F[q] = {static_cast<float>(fn * m.nx - fs * m.nz), static_cast<float>(fn * m.nz + fs * m.nx), static_cast<float>(fs),
                static_cast<float>(fs * m.half_gap)};
      }
    }

    shares.add_busy(thread, team, omp_get_wtime() - started);
#pragma omp barrier
    started = omp_get_wtime();
    // Gather per disc in incidence order, then gravity (eq. 9) and body load (eq. 8–9).
    const double shrink = laws::second_kick_shrink(damping_c, h);
    const double g = laws::gravity_at(gravity, model.loads.gravity_ramp, time);
    const bool body = model.loads.ground.apply == MotionApply::body;
    const double ax = body ? -ground_acc_x(time) : 0.0;
    const double az = body && !model.loads.ground.z.empty() ? -model.loads.ground.z.acc_at(time) : 0.0;
    for (int64_t k = begin; k < end; ++k) {
      // Both discs of a pair feel the moment ℓ·f_s of the tangential force, ℓ = r + g/2: sum f_s
      // and f_s·g/2, scale the first once.
      // In pair order: the pairs where k is j (their i < k), then k's own.
      double fx = 0.0, fz = 0.0, fs = 0.0, fm = 0.0;
      for (int32_t e = pair_inc.offset[k]; e < pair_inc.offset[k + 1]; ++e) {
        const PairForce& f = F[pair_inc.pair[e]];
        fx -= f.fx; fz -= f.fz; fs += f.fs; fm += f.fm;
      }
      for (int32_t q = c.first[k]; q < c.first[k + 1]; ++q) {
        const PairForce& f = F[q];
        fx += f.fx; fz += f.fz; fs += f.fs; fm += f.fm;
      }
      const bool free = d.support[k] == 0;
      if (free) {
        fx += MS[k] * ax;
        fz += MS[k] * (az - g);
        if (d.division[k] == actuator_division) {  // the actuator's share of this disc: m_k/M
          fx += actuator_fx * MS[k] / actuator_mass;
          fz += actuator_fz * MS[k] / actuator_mass;
        }
      }
      const double moment = K[k].radius * fs + fm;  // Σ ℓ·f_s, ℓ = r + g/2 (laws/relative_motion.hpp)
      d.fx[k] = fx; d.fz[k] = fz; d.moment[k] = moment;
      // Second half kick of the step, here while the disc is in cache (one pass over the discs
      // fewer); damping taken semi-implicitly so it never overshoots. No other disc's gather
      // reads these velocities.
      if (second_half_kick && free) {
        Kinematics& v = d.kin[k];
        const double inv_mass = inverse_mass(v, d.inv_inertia[k]);
        v.vx = laws::second_half_kick(v.vx, fx, inv_mass, shrink, h);
        v.vz = laws::second_half_kick(v.vz, fz, inv_mass, shrink, h);
        v.omega = laws::second_half_kick(v.omega, moment, d.inv_inertia[k], shrink, h);
        worst = std::max(worst, step_fraction(k));
      }
    }
    shares.add_busy(thread, team, omp_get_wtime() - started);
  }
}

void Simulation::Impl::finish_forces(int64_t broken_before, int64_t touching) {
  interactions += static_cast<double>(static_cast<int64_t>(b.size()) + touching);  // pore-springs + element springs

  // Crack log: bonds that changed state this step, sorted so the order is thread-independent.
  const int64_t broken = break_count.load(std::memory_order_relaxed) - broken_before;
  if (broken > 0) {
    const auto buffered = std::min(static_cast<std::size_t>(broken), break_buffer.size());
    break_overflow.insert(break_overflow.end(), break_buffer.begin(), break_buffer.begin() + static_cast<std::ptrdiff_t>(buffered));
    std::sort(break_overflow.begin(), break_overflow.end(), [](const BrokenBond& x, const BrokenBond& y) { return x.bond < y.bond; });
    for (const BrokenBond& e : break_overflow) {
      const uint8_t cause = b.state[static_cast<std::size_t>(e.bond)];
      cracks.push_back({time, e.bond, cause, 0.5 * (d.kin[e.i].x + d.kin[e.j].x), 0.5 * (d.kin[e.i].z + d.kin[e.j].z), e.i, e.j});
      auto& dc = division_cracks[static_cast<std::size_t>(std::min(d.division[e.i], d.division[e.j]))];
      if (cause == static_cast<uint8_t>(BondState::cracked_tension)) { ++dc[0]; ++cracks_tension; }
      else { ++dc[1]; ++cracks_shear; }
    }
    break_overflow.clear();
  }
}

// The actuator's target at time t: linear between the history's points, its first value before
// them and its last after.
double Simulation::Impl::actuator_target(double t) const {
  const Actuator& act = model.loads.actuator;
  if (t <= act.time.front()) return act.target.front();
  if (t >= act.time.back()) return act.target.back();
  const auto it = std::upper_bound(act.time.begin(), act.time.end(), t);
  const auto i = static_cast<std::size_t>(it - act.time.begin());
  const double s = (t - act.time[i - 1]) / (act.time[i] - act.time[i - 1]);
  return act.target[i - 1] + s * (act.target[i] - act.target[i - 1]);
}

// Spring and critical dashpot between the target and the division's centre of mass (model.hpp,
// Actuator); the axial force rises with gravity's ramp. Summed in disc order: thread-independent.
void Simulation::Impl::actuator_force() {
  const Actuator& act = model.loads.actuator;
  double mx = 0.0, mv = 0.0;
  for (int32_t k : actuator_discs) {
    mx += d.mass[k] * d.kin[k].x;
    mv += d.mass[k] * d.kin[k].vx;
  }
  const double u = mx / actuator_mass - actuator_x0, v = mv / actuator_mass;
  const double omega = 2.0 * std::numbers::pi * act.frequency;
  const double k = actuator_mass * omega * omega, c = 2.0 * actuator_mass * omega;
  const double h = 1e-3 / act.frequency;  // target velocity by a central difference over a short interval
  const double target_v = (actuator_target(time + h) - actuator_target(time - h)) / (2.0 * h);
  actuator_fx = k * (actuator_target(time) - u) + c * (target_v - v);
  actuator_fz = -laws::gravity_at(act.axial_force, model.loads.gravity_ramp, time);
}

// A disc far outside the model (bounds_margin × its size beyond the initial box) has fallen or
// been flung off the structure and its ground: nothing can reach it again, so it is frozen
// there (no velocity, no inverse mass: the half kicks leave it at rest, and it takes no more
// work from gravity) and listed, instead of ending the run. Its kinetic energy leaves the
// account with it, which the energy watchdog (KE ≤ what the loads supplied) allows.
void Simulation::Impl::lose(int64_t k) {
  Kinematics& q = d.kin[static_cast<std::size_t>(k)];
  lost.push_back({time, static_cast<int32_t>(k), q.x, q.z});
  q.vx = 0.0;
  q.vz = 0.0;
  q.omega = 0.0;
  d.inv_inertia[static_cast<std::size_t>(k)] = 0.0;
}

// A disc that moves more than a quarter of its radius in one step, or a non-finite value,
// means the explicit scheme has gone unstable; a free disc far outside the model is lost
// (lose()); a support there has been driven off by its load.
bool Simulation::Impl::watchdog(double worst) {
  const int64_t n = static_cast<int64_t>(d.size());
  const bool check_box = steps % 256 == 0;
  if (worst < 0.25 && !check_box) return true;
  for (int64_t k = 0; k < n; ++k) {
    const double s = step_fraction(k);
    const bool bad_step = !(s < 0.25);
    const bool outside = d.kin[k].x < box_xmin || d.kin[k].x > box_xmax || d.kin[k].z < box_zmin || d.kin[k].z > box_zmax;
    if (!bad_step && !outside) continue;
    if (!bad_step && d.support[k] == 0 && std::isfinite(d.kin[k].x) && std::isfinite(d.kin[k].z)) {
      if (d.inv_inertia[static_cast<std::size_t>(k)] != 0.0) lose(k);
      continue;
    }
    std::ostringstream msg;
    msg << "unstable at step " << steps << " (t = " << time << " s): disc " << k << " at (" << d.kin[k].x << ", "
        << d.kin[k].z << ") m";
    if (bad_step)
      msg << " moved " << s << " of its radius in one step; dt = " << dt << " s (" << dt_choice.criterion
          << ") is too large for the stiffness, or a load is far too strong: lower time_step.factor, "
             "check the spring constants and the load";
    else
      msg << " left the model's bounds; check supports, loads and the load's units";
    instability = msg.str();
    return false;
  }
  return true;
}

Simulation::Simulation(Model model) : impl_(std::make_unique<Impl>()) {
  impl_->model = std::move(model);
  impl_->setup();
}

Simulation::~Simulation() = default;

void Simulation::set_threads(int threads) {
  Impl& s = *impl_;
  s.threads = std::max(1, threads);
  s.shares.reset(static_cast<int64_t>(s.d.size()), s.threads);
}
int Simulation::threads() const { return impl_->threads; }
const std::vector<LostDisc>& Simulation::lost_discs() const { return impl_->lost; }

bool Simulation::step() {
  Impl& s = *impl_;
  if (!s.instability.empty()) return false;
  Discs& d = s.d;
  const double h = s.dt;
  const double c = s.damping_c;
  const double half_skin = std::max(0.0, 0.5 * s.skin - s.ref_rounding);
  const double half_skin2 = half_skin * half_skin;
  const SupportStep supports = s.support_step(s.time, s.time + h);
  s.time = static_cast<double>(s.steps + 1) * h;  // no round-off accumulation over 10⁶ steps
  ++s.steps;
  const int64_t broken_before = s.break_count.load(std::memory_order_relaxed);
  std::atomic<int> moved_far{0};
  int64_t touching = 0;
  double worst = 0.0;

  // One parallel region per step (each synchronisation costs µs on a VM, which small models
  // feel): half kick and drift of the free discs (velocity Verlet = central difference,
  // eq. 1–2) and the prescribed motion of the supports, each thread on its share; then, unless
  // a disc moved more than half the skin and the Verlet list must be rebuilt first, the forces
  // and the closing half kick.
#pragma omp parallel num_threads(s.threads) reduction(+ : touching) reduction(max : worst)
  {
    const int thread = omp_get_thread_num(), team = omp_get_num_threads();
    const auto [begin, end] = s.shares.share(thread, team);
    const double started = omp_get_wtime();
    bool far = false;
    for (int64_t k = begin; k < end; ++k) {
      if (d.support[k] != 0) continue;
      Kinematics& q = d.kin[k];
      const double inv_mass = inverse_mass(q, d.inv_inertia[k]);
      q.vx = laws::first_half_kick(q.vx, d.fx[k], inv_mass, c, h);
      q.vz = laws::first_half_kick(q.vz, d.fz[k], inv_mass, c, h);
      q.omega = laws::first_half_kick(q.omega, d.moment[k], d.inv_inertia[k], c, h);
      q.x += h * q.vx;
      q.z += h * q.vz;
      d.phi[k] += h * q.omega;
      const double ex = q.x - d.x_ref[k], ez = q.z - d.z_ref[k];
      far = far || ex * ex + ez * ez > half_skin2;
    }
    const auto& sd = s.support_discs;
    const auto first = std::lower_bound(sd.begin(), sd.end(), begin), last = std::lower_bound(sd.begin(), sd.end(), end);
    for (auto it = first; it != last; ++it) {
      s.prescribe_support(static_cast<std::size_t>(it - sd.begin()), supports);
      const double ex = d.kin[*it].x - d.x_ref[*it], ez = d.kin[*it].z - d.z_ref[*it];
      far = far || ex * ex + ez * ez > half_skin2;
    }
    if (far) moved_far.store(1, std::memory_order_relaxed);
    s.shares.add_busy(thread, team, omp_get_wtime() - started);
#pragma omp barrier
    if (moved_far.load(std::memory_order_relaxed) == 0) s.force_pass(thread, team, true, broken_before, touching, worst);
  }
  if (moved_far.load(std::memory_order_relaxed) != 0) {
    s.rebuild_contacts();
    worst = s.compute_forces(true);  // and the second half kick
  } else {
    s.finish_forces(broken_before, touching);
  }
  s.shares.after_step();
  return s.watchdog(worst);
}

double Simulation::time() const { return impl_->time; }
int64_t Simulation::steps() const { return impl_->steps; }
double Simulation::dt() const { return impl_->dt; }
const TimeStepChoice& Simulation::time_step() const { return impl_->dt_choice; }
const Model& Simulation::model() const { return impl_->model; }
const Discs& Simulation::discs() const { return impl_->d; }
const Bonds& Simulation::bonds() const { return impl_->b; }
const Contacts& Simulation::contacts() const { return impl_->c; }
const PairTable& Simulation::pair_table() const { return impl_->table; }
const std::vector<CrackEvent>& Simulation::cracks() const { return impl_->cracks; }
const std::vector<std::array<int64_t, 2>>& Simulation::division_cracks() const { return impl_->division_cracks; }
const std::string& Simulation::instability() const { return impl_->instability; }
int64_t Simulation::neighbour_rebuilds() const { return impl_->rebuilds; }
double Simulation::initial_mass_height() const { return impl_->initial_mass_height; }
std::vector<std::array<double, 2>> Simulation::initial_positions() const {
  const Impl& s = *impl_;
  if (s.steps != 0) throw std::logic_error("initial_positions() after the first step: they are not kept");
  std::vector<std::array<double, 2>> xz(s.d.size());
  for (std::size_t k = 0; k < xz.size(); ++k) xz[k] = {s.d.kin[k].x, s.d.kin[k].z};
  for (std::size_t k = 0; k < s.support_discs.size(); ++k) xz[static_cast<std::size_t>(s.support_discs[k])] = s.support_origin[k];
  return xz;
}
int64_t Simulation::touching_contacts() const {
  const Impl& s = *impl_;
  int64_t n = 0;
  s.c.for_each([&](int32_t, int32_t i, int32_t j) { n += overlapping(s.d.kin[i], s.d.kin[j]); });
  return n;
}
// The spring force of a bond at the current positions, from the law the force pass applies
// (laws::pore_spring, with no slip this instant): its state is the one the force pass left.
double Simulation::Impl::bond_distance(int32_t i, int32_t j) const {
  const double dx = d.kin[j].x - d.kin[i].x, dz = d.kin[j].z - d.kin[i].z;
  return std::sqrt(dx * dx + dz * dz);
}
laws::PoreSpringResult Simulation::Impl::bond_spring(int32_t bond, int32_t i, int32_t j, uint16_t row) const {
  const auto q = static_cast<std::size_t>(bond);
  return laws::pore_spring(table.rows[row], bond_distance(i, j), b.rest_length[q], b.shear_force[q], 0.0,
                           static_cast<BondState>(b.state[q]), b.softening[q], b.crush[q]);
}
double Simulation::Impl::bond_bar_force(int32_t bond, int32_t i, int32_t j, uint16_t row) const {
  const auto q = static_cast<std::size_t>(bond);
  return laws::bar_spring(table.rows[row], bond_distance(i, j), b.rest_length[q], b.bar_shear[q], 0.0, b.bar_plastic[q],
                          b.bar_ruptured[q] != 0).normal;
}
// The concrete spring and the bar beside it (laws::bar_spring), as the force pass applies them.
double Simulation::Impl::bond_normal_force(int32_t bond, int32_t i, int32_t j, uint16_t row) const {
  return bond_spring(bond, i, j, row).normal + bond_bar_force(bond, i, j, row);
}

void Simulation::bond_normal_forces(std::vector<double>& out) const {
  const Impl& s = *impl_;
  out.resize(s.b.size());
  s.c.for_each_bond([&](int32_t q, int32_t i, int32_t j, int32_t bond) {
    out[static_cast<std::size_t>(bond)] = s.bond_normal_force(bond, i, j, s.c.row(static_cast<std::size_t>(q)));
  });
}

std::vector<std::array<int32_t, 2>> Simulation::bond_ends() const {
  const Impl& s = *impl_;
  std::vector<std::array<int32_t, 2>> ends(s.b.size());
  s.c.for_each_bond([&](int32_t, int32_t i, int32_t j, int32_t bond) { ends[static_cast<std::size_t>(bond)] = {i, j}; });
  return ends;
}

double Simulation::contact_normal_force(std::size_t q, int32_t i_disc) const {
  const Impl& s = *impl_;
  const auto i = static_cast<std::size_t>(i_disc), j = static_cast<std::size_t>(s.c.j[q]);
  const double dx = s.d.kin[j].x - s.d.kin[i].x, dz = s.d.kin[j].z - s.d.kin[i].z;
  const double overlap = s.d.kin[i].radius + s.d.kin[j].radius - std::sqrt(dx * dx + dz * dz);
  return laws::contact_spring(s.table.rows[s.c.row(q)], overlap, s.c.shear_force[q], 0.0).compression;
}

double Simulation::actuator_power() const {
  const Impl& s = *impl_;
  double mvx = 0.0, mvz = 0.0;
  for (int32_t k : s.actuator_discs) {
    mvx += s.d.mass[k] * s.d.kin[k].vx;
    mvz += s.d.mass[k] * s.d.kin[k].vz;
  }
  return s.actuator_discs.empty() ? 0.0 : (s.actuator_fx * mvx + s.actuator_fz * mvz) / s.actuator_mass;
}

double Simulation::actuator_height() const { return impl_->actuator_z0; }

double Simulation::mean_interactions() const {
  return impl_->steps > 0 ? impl_->interactions / static_cast<double>(impl_->steps + 1) : impl_->interactions;
}

Observables Simulation::observe() const {
  const Impl& s = *impl_;
  const Discs& d = s.d;
  Observables o;
  o.time = s.time;
  const GroundMotion& gm = s.model.loads.ground;
  o.ground_acceleration = s.ground_acc_x(s.time);
  o.ground_displacement = gm.apply == MotionApply::support && !gm.x.empty() ? gm.x.disp_at(s.time) : 0.0;
  double ke = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (d.support[k] == 0)
      ke += 0.5 * d.mass[k] * (d.kin[k].vx * d.kin[k].vx + d.kin[k].vz * d.kin[k].vz +
                               0.5 * d.kin[k].radius * d.kin[k].radius * d.kin[k].omega * d.kin[k].omega);
    if (s.ground_group != 0 && d.support[k] == s.ground_group) {
      o.base_shear += d.fx[k];
      o.base_vertical -= d.fz[k];
    }
    if (s.platen_top != 0 && d.support[k] == s.platen_top) o.platen_force += d.fz[k];
  }
  o.kinetic_energy = ke;
  if (!s.actuator_discs.empty()) {
    double mx = 0.0;
    for (int32_t k : s.actuator_discs) mx += d.mass[k] * d.kin[k].x;
    o.actuator_force = s.actuator_fx;
    o.actuator_displacement = mx / s.actuator_mass - s.actuator_x0;
    o.actuator_power = actuator_power();
  }
  if (!s.top_discs.empty()) {
    double sum = 0.0;
    for (const auto& r : s.top_discs) sum += d.kin[r.disc].x - r.x0;
    o.top_displacement = sum / static_cast<double>(s.top_discs.size()) - o.ground_displacement;
  }
  if (!s.left_discs.empty() && !s.right_discs.empty()) {
    double l = 0.0, r = 0.0;
    for (const auto& e : s.left_discs) l += d.kin[e.disc].x - e.x0;
    for (const auto& e : s.right_discs) r += d.kin[e.disc].x - e.x0;
    o.lateral_strain = (r / static_cast<double>(s.right_discs.size()) - l / static_cast<double>(s.left_discs.size())) / s.width0;
  }
  auto drop = [&](const Impl::ReferenceDisc& r) { return r.disc < 0 ? 0.0 : r.z0 - d.kin[r.disc].z; };
  if (s.platen_top != 0) o.platen_displacement = drop(s.platen_top_disc) - drop(s.platen_bottom_disc);
  // Strain energy: what the pore-springs hold (laws::pore_spring_stored_energy), ½k·δ² in the
  // element springs' normal and F_t²/(2k_s) in their tangential parts; fracture work: what the
  // pore-springs have dissipated by cracking (laws::pore_spring_fracture_work); crushing work: by
  // crushing (laws::pore_spring_crushing_work).
  double se = 0.0, fw = 0.0, cw = 0.0;
  s.c.for_each_bond([&](int32_t q, int32_t i, int32_t j, int32_t bond) {
    const uint16_t row = s.c.row(static_cast<std::size_t>(q));
    const PairParams& p = s.table.rows[row];
    const auto k = static_cast<std::size_t>(bond);
    const double stretch = s.bond_distance(i, j) - s.b.rest_length[k];
    se += laws::pore_spring_stored_energy(p, stretch, s.b.rest_length[k], s.b.crush[k], s.bond_spring(bond, i, j, row).normal,
                                          s.b.shear_force[k]);
    if (p.bar_area > 0.0) se += laws::bar_stored_energy(p, s.b.rest_length[k], s.bond_bar_force(bond, i, j, row), s.b.bar_shear[k]);
    fw += laws::pore_spring_fracture_work(p, s.b.rest_length[k], s.b.softening[k]);
    cw += laws::pore_spring_crushing_work(p, s.b.rest_length[k], s.b.crush[k]);
  });
  s.c.for_each([&](int32_t q, int32_t i, int32_t j) {
    if (!overlapping(d.kin[i], d.kin[j])) return;
    const PairParams& p = s.table.rows[s.c.row(static_cast<std::size_t>(q))];
    const double fn = contact_normal_force(q, i), fs = s.c.shear_force[q];
    if (p.kn_contact > 0.0) se += 0.5 * fn * fn / p.kn_contact;
    if (p.ks_contact > 0.0) se += 0.5 * fs * fs / p.ks_contact;
  });
  o.strain_energy = se;
  o.fracture_work = fw;
  o.crushing_work = cw;
  o.cracks_tension = s.cracks_tension;
  o.cracks_shear = s.cracks_shear;
  return o;
}

}  // namespace mdem::solver
