// Saving and restoring the state of a run (see checkpoint.hpp), and finding where to resume.
//
// Design note. The checkpoint is the *state*, not a recipe: disc kinematics and forces of the
// last force pass, bond and contact histories, the Verlet list as it is (rebuilding it would
// change when the next rebuild happens), crack log and counters, plus the run loop's cadence and
// watchdog accounts. What setup() derives from the model (masses, pair table, bonds, Δt,
// reference discs, bounds) is rebuilt from the scenario and checked against a fingerprint
// instead of being stored, so a checkpoint costs ~92 bytes per disc + ~9 per bond + ~14 per
// Verlet pair. An XXH3 checksum over all of it turns any damage into a clear refusal.
#include "solver/checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <optional>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "mdem/input_error.hpp"
#include "mdem/hash.hpp"
#include "solver/neighbours.hpp"
#include "solver/run.hpp"
#include "solver/simulation_impl.hpp"

namespace mdem::solver {

struct CheckpointAccess {
  static Simulation::Impl& impl(Simulation& s) { return *s.impl_; }
  static const Simulation::Impl& impl(const Simulation& s) { return *s.impl_; }
};

namespace {

// 2: one Verlet list with the bonds in it; 3: stored by i (CSR), no per-pair results;
// 4: the checksum is XXH3-64 (was FNV-1a); 5: the pore-springs' softening ξ; 6: the bars' plastic
// strain and rupture; 8: the pore-springs' crush c.
constexpr int64_t kFormat = 8;
const std::string kGroup = "/checkpoint";
static_assert(sizeof(Kinematics) == 6 * sizeof(double) && std::is_trivially_copyable_v<Kinematics>);

using mdem::Hasher;

template <typename To, typename From>
std::vector<To> flatten(const std::vector<From>& v) {
  static_assert(sizeof(From) % sizeof(To) == 0);
  std::vector<To> out(v.size() * (sizeof(From) / sizeof(To)));
  if (!v.empty()) std::memcpy(out.data(), v.data(), v.size() * sizeof(From));
  return out;
}

template <typename To, typename From>
std::vector<To> unflatten(const std::vector<From>& v) {
  std::vector<To> out(v.size() * sizeof(From) / sizeof(To));
  if (!out.empty()) std::memcpy(out.data(), v.data(), out.size() * sizeof(To));
  return out;
}

// Scalars of the checkpoint, hashed in this order (attributes of /checkpoint).
struct Scalars {
  int64_t format = kFormat, steps = 0, rebuilds = 0, break_count = 0, cracks_tension = 0, cracks_shear = 0;
  int64_t discs = 0, bonds = 0, contacts = 0, cracks = 0, divisions = 0, fingerprint = 0;
  int64_t total_steps = 0, frame_every = 0, series_every = 0;
  double time = 0.0, interactions = 0.0, dt = 0.0, step_loop_seconds = 0.0;
  double e_initial = 0.0, e_support = 0.0, e_body = 0.0, e_body_power = 0.0, e_time = 0.0;

  template <typename F>
  void visit(F&& f) {
    f("format", format); f("steps", steps); f("rebuilds", rebuilds); f("break_count", break_count);
    f("cracks_tension", cracks_tension); f("cracks_shear", cracks_shear); f("discs", discs); f("bonds", bonds);
    f("contacts", contacts); f("cracks", cracks); f("divisions", divisions); f("fingerprint", fingerprint);
    f("total_steps", total_steps); f("frame_every", frame_every); f("series_every", series_every);
    f("time", time); f("interactions", interactions); f("dt", dt); f("step_loop_seconds", step_loop_seconds);
    f("energy_initial", e_initial); f("energy_support_work", e_support); f("energy_body_work", e_body);
    f("energy_body_power", e_body_power); f("energy_time", e_time);
  }
};

// Arrays of the checkpoint, one dataset each under /checkpoint, hashed in this order.
struct Arrays {
  std::vector<double> kin, phi, fx, fz, moment;  // kin: x, z, vx, vz, omega, radius per disc
  std::vector<float> x_ref, z_ref;
  std::vector<double> bond_shear, bond_softening, bond_crush, bar_plastic, bar_shear;
  std::vector<uint8_t> bond_state, bar_ruptured;
  std::vector<int32_t> contact_first, contact_j;
  std::vector<double> contact_shear;
  std::vector<uint16_t> contact_params;
  std::vector<double> crack_time, crack_x, crack_z;
  std::vector<int32_t> crack_bond, crack_i, crack_j;
  std::vector<uint8_t> crack_cause;
  std::vector<int64_t> division_cracks, rows;
  std::vector<double> lost_time, lost_x, lost_z;  // Simulation::lost_discs()
  std::vector<int32_t> lost_disc;

  template <typename F>
  void visit(F&& f) {
    f("kinematics", kin); f("phi", phi); f("fx", fx); f("fz", fz); f("moment", moment);
    f("x_ref", x_ref); f("z_ref", z_ref);
    f("bond_shear_force", bond_shear); f("bond_state", bond_state); f("bond_softening", bond_softening);
    f("bond_crush", bond_crush);
    f("bar_plastic", bar_plastic); f("bar_shear", bar_shear); f("bar_ruptured", bar_ruptured);
    f("contact_first", contact_first); f("contact_j", contact_j); f("contact_shear_force", contact_shear);
    f("contact_params", contact_params);
    f("crack_time", crack_time); f("crack_x", crack_x); f("crack_z", crack_z); f("crack_bond", crack_bond); f("crack_i", crack_i); f("crack_j", crack_j);
    f("crack_cause", crack_cause); f("division_cracks", division_cracks); f("rows", rows);
    f("lost_time", lost_time); f("lost_disc", lost_disc); f("lost_x", lost_x); f("lost_z", lost_z);
  }
};

uint64_t checksum(Scalars& s, Arrays& a, const std::vector<std::string>& row_names) {
  Hasher h;
  s.visit([&](const char* name, auto& v) { h.text(name); h.value(v); });
  a.visit([&](const char* name, auto& v) { h.text(name); h.array(v); });
  for (const auto& n : row_names) h.text(n);
  return h.digest();
}

struct Loaded {
  Scalars s;
  Arrays a;
  std::vector<std::string> row_names;
};

Loaded load(const h5::File& f) {
  if (!f.exists(kGroup)) throw std::runtime_error("no checkpoint in it");
  Loaded L;
  const auto format = f.attr_int(kGroup, "format");
  if (!format) throw std::runtime_error("damaged checkpoint: no format attribute");
  if (*format != kFormat)
    throw std::runtime_error("checkpoint format " + std::to_string(*format) + " (this mdem reads format " +
                             std::to_string(kFormat) + ": written by another version of mdem; run again from the start)");
  L.s.visit([&](const char* name, auto& v) {
    using T = std::decay_t<decltype(v)>;
    std::optional<T> got;
    if constexpr (std::is_same_v<T, double>) got = f.attr_double(kGroup, name);
    else got = f.attr_int(kGroup, name);
    if (!got) throw std::runtime_error(std::string("damaged checkpoint: no attribute ") + name);
    v = *got;
  });
  L.a.visit([&](const char* name, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    v = f.read<T>(kGroup + "/" + name);
  });
  L.row_names = f.read_strings(kGroup + "/row_names");
  const auto stored = f.attr_int(kGroup, "checksum");
  if (!stored || static_cast<uint64_t>(*stored) != checksum(L.s, L.a, L.row_names))
    throw std::runtime_error("damaged checkpoint: checksum mismatch");
  // Shapes agree with the counts (the checksum already vouches for them; this keeps a
  // hand-edited file from indexing out of range).
  const auto n = static_cast<std::size_t>(L.s.discs), m = static_cast<std::size_t>(L.s.bonds);
  const auto c = static_cast<std::size_t>(L.s.contacts), k = static_cast<std::size_t>(L.s.cracks);
  bool ok = L.s.discs >= 0 && L.s.bonds >= 0 && L.s.contacts >= 0 && L.s.cracks >= 0 && L.s.divisions >= 0;
  for (auto* v : {&L.a.phi, &L.a.fx, &L.a.fz, &L.a.moment}) ok = ok && v->size() == n;
  ok = ok && L.a.x_ref.size() == n && L.a.z_ref.size() == n;
  ok = ok && L.a.kin.size() == 6 * n && L.a.bond_shear.size() == m && L.a.bond_state.size() == m && L.a.bond_softening.size() == m &&
       L.a.bond_crush.size() == m &&
       L.a.bar_plastic.size() == m && L.a.bar_shear.size() == m && L.a.bar_ruptured.size() == m &&
       L.a.contact_first.size() == n + 1 && L.a.contact_j.size() == c &&
       L.a.contact_shear.size() == c && L.a.contact_params.size() == c &&
       L.a.crack_time.size() == k && L.a.crack_i.size() == k && L.a.crack_j.size() == k && L.a.crack_x.size() == k &&
       L.a.crack_z.size() == k && L.a.crack_bond.size() == k && L.a.crack_cause.size() == k &&
       L.a.division_cracks.size() == 2 * static_cast<std::size_t>(L.s.divisions) &&
       L.a.rows.size() == L.row_names.size() && L.s.frame_every > 0 && L.s.series_every > 0 && L.s.steps >= 0;
  ok = ok && L.a.contact_first[0] == 0 && static_cast<std::size_t>(L.a.contact_first[n]) == c;
  ok = ok && L.a.lost_time.size() == L.a.lost_disc.size() && L.a.lost_x.size() == L.a.lost_disc.size() &&
       L.a.lost_z.size() == L.a.lost_disc.size();
  for (int32_t k : L.a.lost_disc) ok = ok && k >= 0 && static_cast<std::size_t>(k) < n;
  for (std::size_t i = 0; ok && i < n; ++i) {
    ok = L.a.contact_first[i] <= L.a.contact_first[i + 1];
    for (int32_t q = L.a.contact_first[i]; ok && q < L.a.contact_first[i + 1]; ++q) {
      const int32_t j = L.a.contact_j[static_cast<std::size_t>(q)];
      ok = static_cast<int32_t>(i) < j && static_cast<std::size_t>(j) < n;
    }
  }
  for (std::size_t q = 0; ok && q < k; ++q)
    ok = L.a.crack_bond[q] >= 0 && static_cast<std::size_t>(L.a.crack_bond[q]) < m && L.a.crack_i[q] >= 0 &&
         L.a.crack_i[q] < L.a.crack_j[q] && static_cast<std::size_t>(L.a.crack_j[q]) < n;
  // Every bond in the list (the bonded pairs are the bonds, in order).
  int64_t bonded = 0;
  for (std::size_t q = 0; ok && q < c; ++q) bonded += (L.a.contact_params[q] & Contacts::kBonded) != 0;
  ok = ok && bonded == L.s.bonds;
  if (!ok) throw std::runtime_error("damaged checkpoint: inconsistent sizes");
  return L;
}

CheckpointInfo info_of(const Loaded& L) {
  CheckpointInfo info;
  info.steps = L.s.steps;
  info.time = L.s.time;
  info.loop.total_steps = L.s.total_steps;
  info.loop.frame_every = L.s.frame_every;
  info.loop.series_every = L.s.series_every;
  info.loop.step_loop_seconds = L.s.step_loop_seconds;
  info.loop.energy = {L.s.e_initial, L.s.e_support, L.s.e_body, L.s.e_body_power, L.s.e_time};
  info.row_names = L.row_names;
  info.rows = L.a.rows;
  return info;
}

// XXH3 over the model, field by field (no padding bytes).
struct ModelHasher : Hasher {
  void motion(const SampledMotion& m) { value(m.dt); array(m.acc); array(m.vel); array(m.disp); }
};

}  // namespace

uint64_t model_fingerprint(const Model& model) {
  ModelHasher h;
  const Assembly& a = model.assembly;
  h.value(a.thickness); h.array(a.x); h.array(a.z); h.array(a.radius); h.array(a.division); h.array(a.support);
  for (const auto& s : a.division_names) h.text(s);
  for (const auto& s : a.support_names) h.text(s);
  for (const Joint& j : a.joints) { h.value(j.a); h.value(j.b); h.value(j.kind); }
  for (const Material& m : model.materials) {
    for (double v : {m.density, m.packing_fraction, m.kn_contact, m.ks_contact, m.kn_pore, m.ks_pore, m.alpha, m.beta,
                     m.cohesion, m.pore_friction, m.contact_friction, m.dashpot_ratio, m.softening_opening, m.compression_peak_strain, m.compression_shape, m.bar_area, m.bar_inertia,
                     m.bar_modulus, m.bar_yield, m.bar_hardening, m.bar_rupture_strain, m.cap ? 1.0 : 0.0})
      h.value(v);
  }
  h.array(model.added_mass);
  const Loads& L = model.loads;
  h.value(L.gravity); h.value(L.gravity_ramp); h.value(L.ground.apply);
  h.motion(L.ground.x); h.motion(L.ground.z);
  for (const SupportMotion& s : L.supports) { h.value(s.kind); h.value(s.vx); h.value(s.vz); }
  h.value(L.actuator.division); h.array(L.actuator.time); h.array(L.actuator.target);
  h.value(L.actuator.frequency); h.value(L.actuator.axial_force);
  const Settings& s = model.settings;
  for (double v : {s.dt, s.dt_safety, s.dt_factor, s.damping_ratio, s.damping_frequency, s.skin, s.bounds_margin})
    h.value(v);
  h.value(s.seed);
  return h.digest();
}

void save_checkpoint(h5::File& f, const Simulation& sim, const LoopState& loop, const std::vector<std::string>& row_names,
                     const std::vector<int64_t>& rows) {
  const auto& im = CheckpointAccess::impl(sim);
  Scalars s;
  s.steps = im.steps; s.rebuilds = im.rebuilds; s.break_count = im.break_count.load();
  s.cracks_tension = im.cracks_tension; s.cracks_shear = im.cracks_shear;
  s.discs = static_cast<int64_t>(im.d.size()); s.bonds = static_cast<int64_t>(im.b.size());
  s.contacts = static_cast<int64_t>(im.c.size()); s.cracks = static_cast<int64_t>(im.cracks.size());
  s.divisions = static_cast<int64_t>(im.division_cracks.size());
  s.fingerprint = static_cast<int64_t>(im.fingerprint);
  s.total_steps = loop.total_steps; s.frame_every = loop.frame_every; s.series_every = loop.series_every;
  s.time = im.time; s.interactions = im.interactions; s.dt = im.dt; s.step_loop_seconds = loop.step_loop_seconds;
  s.e_initial = loop.energy.initial; s.e_support = loop.energy.support_work; s.e_body = loop.energy.body_work;
  s.e_body_power = loop.energy.body_power; s.e_time = loop.energy.last_time;

  Arrays a;
  const Discs& d = im.d;
  a.kin = flatten<double>(d.kin); a.phi = d.phi;
  a.fx = d.fx; a.fz = d.fz; a.moment = d.moment; a.x_ref = d.x_ref; a.z_ref = d.z_ref;
  a.bond_shear = im.b.shear_force; a.bond_state = im.b.state; a.bond_softening = im.b.softening;
  a.bond_crush = im.b.crush;
  a.bar_plastic = im.b.bar_plastic; a.bar_shear = im.b.bar_shear; a.bar_ruptured = im.b.bar_ruptured;
  a.contact_first = im.c.first; a.contact_j = im.c.j; a.contact_shear = im.c.shear_force;
  a.contact_params = im.c.params;
  for (const CrackEvent& e : im.cracks) {
    a.crack_time.push_back(e.time); a.crack_x.push_back(e.x); a.crack_z.push_back(e.z);
    a.crack_bond.push_back(e.bond); a.crack_cause.push_back(e.cause);
    a.crack_i.push_back(e.i); a.crack_j.push_back(e.j);
  }
  for (const auto& dc : im.division_cracks) { a.division_cracks.push_back(dc[0]); a.division_cracks.push_back(dc[1]); }
  for (const LostDisc& l : im.lost) {
    a.lost_time.push_back(l.time); a.lost_disc.push_back(l.disc); a.lost_x.push_back(l.x); a.lost_z.push_back(l.z);
  }
  a.rows = rows;

  f.group(kGroup);
  s.visit([&](const char* name, auto& v) { f.attr(kGroup, name, v); });
  // State is high-entropy doubles: deflate would cost time for little room.
  a.visit([&](const char* name, auto& v) { f.write(kGroup + "/" + name, v, {}, false); });
  f.write_strings(kGroup + "/row_names", row_names);
  f.attr(kGroup, "checksum", static_cast<int64_t>(checksum(s, a, row_names)));
}

CheckpointInfo verify_checkpoint(const h5::File& f) { return info_of(load(f)); }

CheckpointInfo restore_checkpoint(const h5::File& f, Simulation& sim) {
  Loaded L = load(f);
  auto& im = CheckpointAccess::impl(sim);
  const Scalars& s = L.s;
  std::string differs;
  if (static_cast<uint64_t>(s.fingerprint) != im.fingerprint) differs = "the model";
  else if (s.discs != static_cast<int64_t>(im.d.size()) || s.bonds != static_cast<int64_t>(im.b.size())) differs = "the element count";
  else if (std::memcmp(&s.dt, &im.dt, sizeof(double)) != 0) differs = "the time step";
  else if (s.divisions != static_cast<int64_t>(im.division_cracks.size())) differs = "the divisions";
  if (!differs.empty())
    throw InputError(f.path() + ": " + differs +
                     " built from the scenario differs from the one checkpointed; a resume needs the same inputs "
                     "(scenario, material and record files) as the interrupted run");
  for (uint16_t p : L.a.contact_params)
    if ((p & ~Contacts::kBonded) >= im.table.rows.size())
      throw std::runtime_error("damaged checkpoint: contact parameters out of range");
  // Each disc's bonded pairs are its bonds (their count per disc is fixed at t = 0).
  const std::vector<int32_t>& bond_first = im.c.bond_first;
  for (std::size_t i = 0; i + 1 < bond_first.size(); ++i) {
    int32_t bonded = 0;
    for (int32_t q = L.a.contact_first[i]; q < L.a.contact_first[i + 1]; ++q)
      bonded += (L.a.contact_params[static_cast<std::size_t>(q)] & Contacts::kBonded) != 0;
    if (bonded != bond_first[i + 1] - bond_first[i])
      throw std::runtime_error("damaged checkpoint: a bond is missing from the Verlet list");
  }
  for (uint8_t st : L.a.bond_state)
    if (st > 2) throw std::runtime_error("damaged checkpoint: bond state out of range");
  for (double xi : L.a.bond_softening)
    if (!(xi >= 0.0 && xi <= 1.0)) throw std::runtime_error("damaged checkpoint: pore-spring softening out of [0, 1]");
  for (double c : L.a.bond_crush)
    if (!(c >= 0.0 && std::isfinite(c))) throw std::runtime_error("damaged checkpoint: a pore-spring's crush is negative or not finite");
  for (double ep : L.a.bar_plastic)
    if (!std::isfinite(ep)) throw std::runtime_error("damaged checkpoint: a bar's plastic strain is not finite");
  for (double v : L.a.bar_shear)
    if (!std::isfinite(v)) throw std::runtime_error("damaged checkpoint: a bar's dowel force is not finite");
  for (uint8_t r : L.a.bar_ruptured)
    if (r > 1) throw std::runtime_error("damaged checkpoint: a bar's rupture flag out of range");

  Arrays& a = L.a;
  Discs& d = im.d;
  d.kin = unflatten<Kinematics>(a.kin); d.phi = std::move(a.phi);
  d.fx = std::move(a.fx); d.fz = std::move(a.fz); d.moment = std::move(a.moment);
  d.x_ref = std::move(a.x_ref); d.z_ref = std::move(a.z_ref);
  im.b.shear_force = std::move(a.bond_shear); im.b.state = std::move(a.bond_state);
  im.b.softening = std::move(a.bond_softening);
  im.b.crush = std::move(a.bond_crush);
  im.b.bar_plastic = std::move(a.bar_plastic); im.b.bar_shear = std::move(a.bar_shear);
  im.b.bar_ruptured = std::move(a.bar_ruptured);
  im.c.first = std::move(a.contact_first); im.c.j = std::move(a.contact_j);
  im.c.shear_force = std::move(a.contact_shear); im.c.params = std::move(a.contact_params);
  std::vector<PairForce>(im.c.size()).swap(im.c.force);  // results are recomputed before they are read
  build_incidence(d.size(), im.c.j, im.pair_inc);
  im.cracks.clear();
  for (std::size_t k = 0; k < a.crack_time.size(); ++k)
    im.cracks.push_back({a.crack_time[k], a.crack_bond[k], a.crack_cause[k], a.crack_x[k], a.crack_z[k], a.crack_i[k], a.crack_j[k]});
  for (std::size_t k = 0; k < im.division_cracks.size(); ++k)
    im.division_cracks[k] = {a.division_cracks[2 * k], a.division_cracks[2 * k + 1]};
  im.lost.clear();
  for (std::size_t k = 0; k < a.lost_disc.size(); ++k) {  // frozen where they were lost (Simulation::Impl::lose)
    im.lost.push_back({a.lost_time[k], a.lost_disc[k], a.lost_x[k], a.lost_z[k]});
    d.inv_inertia[static_cast<std::size_t>(a.lost_disc[k])] = 0.0;
  }
  im.time = s.time; im.steps = s.steps; im.rebuilds = s.rebuilds; im.interactions = s.interactions;
  im.cracks_tension = s.cracks_tension; im.cracks_shear = s.cracks_shear;
  im.break_count.store(s.break_count);
  im.size_break_buffer();
  im.instability.clear();
  return info_of(L);
}

ResumePoint find_resume_point(const std::string& output) {
  std::vector<std::string> problems;
  ResumePoint best;
  bool found = false;
  for (const std::string& candidate : {output, output + ".checkpoint"}) {
    std::error_code ec;
    if (!std::filesystem::exists(candidate, ec)) {
      problems.push_back(candidate + ": no such file");
      continue;
    }
    try {
      if (std::filesystem::is_directory(candidate, ec)) throw std::runtime_error("a directory, not a run file");
      h5::init();
      if (H5Fis_hdf5(candidate.c_str()) <= 0) throw std::runtime_error("damaged: not an HDF5 file");
      h5::File f;
      try {
        f.open(candidate, h5::File::Mode::read);
      } catch (const std::exception&) {
        throw std::runtime_error("damaged: HDF5 cannot open it (truncated or overwritten?)");
      }
      if (!f.exists("/meta")) throw std::runtime_error("not an mdem run file (no /meta)");
      const std::string status = f.attr_string("/meta", "status").value_or("");
      // A finished NAME wins over any checkpoint left beside it (killed between the two).
      if (candidate == output && f.attr_int("/meta", "complete").value_or(0) == 1)
        throw InputError(output + ": the run is complete (status " + status + "); nothing to resume" +
                         (std::filesystem::exists(output + ".checkpoint", ec)
                              ? " (" + output + ".checkpoint is left over and can be deleted)"
                              : ""));
      if (!f.exists(kGroup)) {
        throw std::runtime_error("holds no checkpoint (status " + (status.empty() ? "unknown" : status) + ")");
      }
      CheckpointInfo info;
      try {
        info = verify_checkpoint(f);
      } catch (const std::exception& e) {
        throw std::runtime_error(std::string(e.what()).rfind("damaged", 0) == 0 ? e.what()
                                                                                : "damaged: " + std::string(e.what()));
      }
      const auto scenario = f.attr_string("/meta", "scenario");
      if (!scenario) throw std::runtime_error("damaged: /meta has no scenario");
      if (found && info.steps <= best.steps) {
        problems.push_back(candidate + ": older checkpoint (step " + std::to_string(info.steps) + ")");
        continue;
      }
      if (found) problems.push_back(best.source + ": older checkpoint (step " + std::to_string(best.steps) + ")");
      best = {};
      best.source = candidate;
      best.steps = info.steps;
      best.time = info.time;
      best.scenario = *scenario;
      best.scenario_path = f.attr_string("/meta", "scenario_path").value_or("");
      best.status = status;
      best.end_time = f.attr_double("/meta", "end_time").value_or(0.0);
      best.threads = static_cast<int>(f.attr_int("/meta", "threads").value_or(1));
      found = true;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      problems.push_back(candidate + ": " + e.what());
    }
  }
  if (!found) {
    std::ostringstream msg;
    msg << "cannot resume " << output << ": ";
    for (std::size_t k = 0; k < problems.size(); ++k) msg << (k ? "; " : "") << problems[k];
    throw InputError(msg.str());
  }
  for (const auto& p : problems)
    if (p.find(": no such file") == std::string::npos) best.notes.push_back(p);
  return best;
}

}  // namespace mdem::solver
