// run.h5 writer (docs/output.md), its checkpoints (docs/robustness.md) and its XDMF companion.
#include "solver/run_writer.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <unistd.h>
#ifdef __linux__
#include <linux/fs.h>
#endif

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <pugixml.hpp>

#include "h5/file.hpp"

namespace mdem::solver {

namespace {

constexpr std::size_t kSeriesBuffer = 256;  // rows kept in memory between HDF5 appends
// Rows of a chunk of /frames/contact_*, which are appended a whole chunk at a time: flushing each
// frame (for readers following the run) would otherwise rewrite their deflated, growing last chunk
// anew every frame, each time in new space that the file never gets back.
constexpr hsize_t kContactChunk = 65536;

// SOURCE_DATE_EPOCH set: the file is to be reproducible, so it keeps no wall time either
// (/meta step_loop_seconds is 0; run.log still says how long the step loop took).
bool reproducible_output() { return std::getenv("SOURCE_DATE_EPOCH") != nullptr; }

// The time a run was created, or SOURCE_DATE_EPOCH when it is set (the reproducible-builds
// convention: seconds since 1970 UTC), so that two runs of one scenario give byte-identical files
// (docs/output.md; mdem sweep's serial and MPI runs, tests/app/test_sweep.cpp).
std::string iso_now() {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long v = std::strtoll(epoch, &end, 10);
    if (end != epoch && *end == '\0' && v >= 0) t = static_cast<std::time_t>(v);
  }
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

[[noreturn]] void fail_errno(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

// Appendable datasets, in one table so that checkpoints and resumes treat them all alike.
enum Set : std::size_t {
  f_time, f_pos, f_vel, f_rot, f_state, f_bond_force, f_contact_offset, f_ci, f_cj, f_cf,
  s_ct, s_cs, s_div_t, s_div_s, k_time, k_bond, k_cause, k_x, k_z, s_first  // then the double series
};
const char* const kSetPaths[] = {
    "/frames/time", "/frames/position", "/frames/velocity", "/frames/rotation", "/frames/bond_state",
    "/frames/bond_normal_force", "/frames/contact_offset", "/frames/contact_i", "/frames/contact_j",
    "/frames/contact_normal_force", "/series/cracks_tension", "/series/cracks_shear",
    "/series/division_cracks_tension", "/series/division_cracks_shear", "/cracks/time", "/cracks/bond",
    "/cracks/cause", "/cracks/x", "/cracks/z"};
const char* const kSeriesNames[] = {"time", "ground_acceleration", "ground_displacement", "base_shear",
                                    "top_displacement", "kinetic_energy", "strain_energy", "platen_force",
                                    "platen_displacement", "lateral_strain", "fracture_work", "base_vertical",
                                    "actuator_force", "actuator_displacement", "crushing_work"};
constexpr std::size_t kSeriesCount = std::size(kSeriesNames);

// `units` and `description` of every dataset of run.h5, in the words of docs/output.md. Units are
// SI; "1" for what has none (counts, indices, codes, text).
struct DatasetDoc {
  const char* path;
  const char* units;
  const char* description;
};
constexpr DatasetDoc kDatasetDocs[] = {
    {"/meta/warnings", "1", "what mdem run warned of at the start, word for word"},
    {"/meta/facts", "1", "what the input built that the arrays do not say (reinforcement, deck cap, record)"},
    {"/meta/lost_discs", "1", "free discs that left the model's bounds (fell or were flung off), frozen where found; only when there are any"},
    {"/divisions/name", "1", "member names; /particles/division and /bonds/division index into this list"},
    {"/divisions/material", "1", "the material of each division as the scenario names it (key, material name, file)"},
    {"/divisions/properties", "1", "the macroscopic properties of each division's material, as calibrated (E, f'c, f_t, G_f, rho)"},
    {"/supports/name", "1", "support groups; /particles/support g > 0 is /supports/name[g-1]"},
    {"/particles/radius", "m", "disc radius"},
    {"/particles/mass", "kg", "disc mass"},
    {"/particles/division", "1", "division (member) of the disc: index into /divisions/name"},
    {"/particles/support", "1", "0 free; g > 0 support group /supports/name[g-1]"},
    {"/particles/initial_position", "m", "(x, z) of the disc at t = 0"},
    {"/particles/index", "1", "0 .. N-1, the disc of each vertex cell of run.xdmf"},
    {"/bonds/i", "1", "first disc of the pore-spring (i < j)"},
    {"/bonds/j", "1", "second disc of the pore-spring (i < j)"},
    {"/bonds/rest_length", "m", "natural length L_ij = D_ij,0 of the pore-spring (paper eq. 5)"},
    {"/bonds/division", "1",
     "division of the pore-spring (of disc i; interface bonds take the lower index): index into /divisions/name"},
    {"/bonds/connectivity", "1", "(i, j) discs of each pore-spring, the polylines of run.xdmf"},
    {"/frames/time", "s", "time of the frame"},
    {"/frames/position", "m", "(x, z) of each disc"},
    {"/frames/velocity", "m/s", "(vx, vz) of each disc"},
    {"/frames/rotation", "rad", "rotation phi of each disc, counter-clockwise in the (x, z) plane"},
    {"/frames/bond_state", "1", "state of each pore-spring: 0 intact, 1 cracked by tension, 2 cracked by shear"},
    {"/frames/bond_normal_force", "N", "normal force of each pore-spring, positive in compression"},
    {"/frames/contact_offset", "1",
     "contacts of frame f are rows contact_offset[f] .. contact_offset[f+1]-1 of /frames/contact_*"},
    {"/frames/contact_i", "1", "first disc of each contact (overlapping discs), all frames concatenated"},
    {"/frames/contact_j", "1", "second disc of each contact (overlapping discs), all frames concatenated"},
    {"/frames/contact_normal_force", "N", "normal force of each contact, positive in compression"},
    {"/series/time", "s", "time of the series sample"},
    {"/series/ground_acceleration", "m/s^2", "horizontal input acceleration (support or body)"},
    {"/series/ground_displacement", "m", "horizontal displacement of the ground supports"},
    {"/series/base_shear", "N", "horizontal force the structure exerts on the ground supports"},
    {"/series/base_vertical", "N", "downward force the structure exerts on the ground supports"},
    {"/series/top_displacement", "m", "mean horizontal displacement of the top discs relative to the ground"},
    {"/series/kinetic_energy", "J", "kinetic energy of the free discs, translational + rotational"},
    {"/series/strain_energy", "J", "strain energy of the pore-springs and contacts"},
    {"/series/fracture_work", "J", "energy the pore-springs have dissipated by cracking"},
    {"/series/crushing_work", "J", "energy the pore-springs have dissipated by crushing (the plateau of their compressive curve)"},
    {"/series/cracks_tension", "1", "cumulative count of pore-springs cracked by tension"},
    {"/series/cracks_shear", "1", "cumulative count of pore-springs cracked by shear"},
    {"/series/platen_force", "N", "vertical force on platen_top, compression positive; 0 without platens"},
    {"/series/platen_displacement", "m", "downward displacement of platen_top relative to platen_bottom"},
    {"/series/lateral_strain", "1", "horizontal strain of the free discs' bounding width (lab tests)"},
    {"/series/actuator_force", "N", "horizontal force of the pushover actuator on the cap; 0 without one"},
    {"/series/actuator_displacement", "m", "mean horizontal displacement of the cap from its start (pushover)"},
    {"/series/division_cracks_tension", "1", "cumulative count of pore-springs cracked by tension, per division"},
    {"/series/division_cracks_shear", "1", "cumulative count of pore-springs cracked by shear, per division"},
    {"/cracks/time", "s", "time the pore-spring cracked"},
    {"/cracks/bond", "1", "the pore-spring that cracked: index into /bonds/*"},
    {"/cracks/cause", "1", "1 tension, 2 shear"},
    {"/cracks/x", "m", "x of the pore-spring's midpoint when it cracked"},
    {"/cracks/z", "m", "z of the pore-spring's midpoint when it cracked"},
};

// Puts a dataset's `units` and `description` on it: the one place run.h5's docs are attached.
void attach_doc(h5::File& f, const std::string& path, const std::string& units, const std::string& description) {
  f.attr(path, "units", units);
  f.attr(path, "description", description);
}

// The same from kDatasetDocs, for a dataset listed there.
void attach_doc(h5::File& f, const std::string& path) {
  for (const DatasetDoc& doc : kDatasetDocs)
    if (path == doc.path) attach_doc(f, path, doc.units, doc.description);
}

}  // namespace

void copy_file(const std::string& from, const std::string& to, bool durable) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) fail_errno("cannot read " + from);
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) {
    ::close(in);
    fail_errno("cannot create " + to);
  }
  auto fail = [&](const std::string& what) {
    const int e = errno;
    ::close(in);
    ::close(out);
    errno = e;
    fail_errno(what);
  };
  bool copied = false;
#if defined(__linux__) && defined(FICLONE)
  copied = ::ioctl(out, FICLONE, in) == 0;  // btrfs, XFS: instant, shares the blocks
#endif
#ifdef __linux__
  if (!copied) {
    for (;;) {
      const ssize_t n = ::copy_file_range(in, nullptr, out, nullptr, 1 << 30, 0);
      if (n == 0) { copied = true; break; }
      if (n > 0) continue;
      if (errno == EINTR) continue;
      if (errno == EXDEV || errno == ENOSYS || errno == EINVAL || errno == EOPNOTSUPP) break;
      fail("cannot copy " + from + " to " + to);
    }
    if (!copied && (::lseek(in, 0, SEEK_SET) < 0 || ::ftruncate(out, 0) != 0 || ::lseek(out, 0, SEEK_SET) < 0))
      fail("cannot copy " + from + " to " + to);
  }
#endif
  if (!copied) {
    std::vector<char> buf(1 << 20);
    for (;;) {
      const ssize_t n = ::read(in, buf.data(), buf.size());
      if (n == 0) break;
      if (n < 0) {
        if (errno == EINTR) continue;
        fail("cannot read " + from);
      }
      for (ssize_t done = 0; done < n;) {
        const ssize_t w = ::write(out, buf.data() + done, static_cast<std::size_t>(n - done));
        if (w < 0) {
          if (errno == EINTR) continue;
          fail("cannot write " + to);
        }
        done += w;
      }
    }
  }
  if (durable && ::fsync(out) != 0) fail("cannot sync " + to + " to disk");
  ::close(in);
  if (::close(out) != 0) fail_errno("cannot write " + to);
}

void durable_rename(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) fail_errno("cannot rename " + from + " to " + to);
  std::filesystem::path folder = std::filesystem::absolute(to).parent_path();
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {  // best effort: some file systems refuse fsync on folders
    ::fsync(dir);
    ::close(dir);
  }
}

namespace {

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_errno("cannot open " + path);
  const int st = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  errno = e;
  if (st != 0) fail_errno("cannot sync " + path + " to disk");
}

}  // namespace

namespace {

// The per-frame arrays run.xdmf shows, and their views /xdmf/<name>/<frame>.
struct FrameArray {
  const char* name;
  const char* units;
};
constexpr FrameArray kFrameArrays[] = {
    {"position", "m"}, {"velocity", "m/s"}, {"rotation", "rad"}, {"bond_state", "1"}, {"bond_normal_force", "N"}};

std::string view_path(const char* name, std::size_t frame) {
  return std::string("/xdmf/") + name + "/" + std::to_string(frame);
}

}  // namespace

// ParaView's XDMF3 readers cannot read part of a dataset (a HyperSlab item crashes them), so each
// frame of each array run.xdmf shows is a virtual dataset, a view of that row of /frames/<name>:
// no data is copied. Made again at each finish (a resumed run has more frames).
void write_frame_views(h5::File& f) {
  f.remove("/xdmf");
  const hsize_t frames = f.dims("/frames/time").at(0);
  if (frames == 0) return;
  f.group("/xdmf");
  for (const FrameArray& a : kFrameArrays) {
    const std::string source = std::string("/frames/") + a.name;
    if (f.dims(source).at(1) == 0) continue;  // no pore-springs: nothing to show
    f.group(std::string("/xdmf/") + a.name);
    for (hsize_t fr = 0; fr < frames; ++fr) {
      const std::string path = view_path(a.name, fr);
      f.write_row_view(path, source, fr);
      f.attr(path, "units", std::string(a.units));
      f.attr(path, "description", "frame " + std::to_string(fr) + " of " + source + " (a view for run.xdmf)");
    }
  }
}

struct RunWriter::Impl {
  explicit Impl(const std::string& path)
      : final_path(path), partial_path(path + ".partial"), checkpoint_path(path + ".checkpoint") {}
  std::string final_path, partial_path, checkpoint_path;
  h5::File file;
  std::size_t n = 0, m = 0, divisions = 0;
  std::vector<h5::Appendable> sets;  // indexed by Set, then s_first + series index
  int64_t contacts_written = 0;
  int64_t last_frame_step = -1;
  // Series: one buffer per dataset, flushed every kSeriesBuffer rows.
  std::vector<std::vector<double>> series_rows;
  std::vector<int64_t> rows_ct, rows_cs, rows_div_t, rows_div_s;
  std::size_t cracks_written = 0;
  std::vector<double> scratch_d;
  // Contacts of the frames written, not yet appended to /frames/contact_* (flush_contacts).
  std::vector<int32_t> contact_i, contact_j;
  std::vector<double> contact_f;
  std::vector<std::string> warnings;
  // Live: NAME.partial is in SWMR mode (docs/output.md, "Looking at a running run"): the datasets
  // only grow, each frame is flushed, and readers opening it with SWMR see the run so far. It goes
  // live at the first append after the file was (re)opened, and ends live before anything that adds
  // objects or attributes (meta, materials, checkpoint_in_place, finish).
  bool live = false;
  bool live_over = false;  // ended for good (the end of the run), or the format cannot (an old checkpoint)
  int partial_lock = -1;   // a shared flock on NAME.partial while HDF5 holds none (live or reopened unlocked)

  h5::Appendable& set(std::size_t k) { return sets[k]; }
  std::vector<std::string> set_paths() const {
    std::vector<std::string> p(std::begin(kSetPaths), std::end(kSetPaths));
    for (const char* s : kSeriesNames) p.push_back(std::string("/series/") + s);
    return p;
  }
  std::vector<int64_t> set_rows() const {
    std::vector<int64_t> r;
    for (const auto& s : sets) r.push_back(static_cast<int64_t>(s.rows()));
    return r;
  }
  void open_sets() {
    sets.clear();
    for (const auto& p : set_paths()) sets.push_back(h5::Appendable::open(file, p));
  }
  void close_sets() {
    for (auto& s : sets) s.close();
  }
  // H5Fstart_swmr_write releases HDF5's exclusive lock on NAME.partial, and the file is reopened
  // without one after a checkpoint; this lock takes its place so that solver::check_output (and
  // any other flock) still sees the file busy. Shared: SWMR readers hold shared locks too.
  void hold_partial_lock() {
    if (partial_lock >= 0) return;
    partial_lock = ::open(partial_path.c_str(), O_RDONLY | O_CLOEXEC);
    if (partial_lock >= 0 && ::flock(partial_lock, LOCK_SH | LOCK_NB) != 0) {  // best effort
      ::close(partial_lock);
      partial_lock = -1;
    }
  }
  void release_partial_lock() {
    if (partial_lock >= 0) ::close(partial_lock);
    partial_lock = -1;
  }
  void go_live() {
    if (live || live_over) return;
    live = file.start_swmr_write();
    if (live) hold_partial_lock();
    else live_over = true;
  }
  // Closing ends SWMR; the file is reopened without HDF5's lock, which the shared locks of readers
  // still following it would refuse.
  void end_live() {
    if (!live) return;
    close_sets();
    file.close();
    file.open(partial_path, h5::File::Mode::write_unlocked);
    open_sets();
    live = false;
    live_over = true;
  }
  void flush_series();
  void write_cracks(const Simulation& sim);
  // Appends the pending contacts up to the last chunk boundary they reach, or `all` of them.
  void flush_contacts(bool all) {
    const hsize_t rows = set(f_ci).rows(), pending = contact_i.size();
    const hsize_t boundary = (rows + pending) / kContactChunk * kContactChunk;
    const hsize_t n = all ? pending : boundary > rows ? boundary - rows : 0;
    if (n == 0) return;
    set(f_ci).append(contact_i.data(), n);
    set(f_cj).append(contact_j.data(), n);
    set(f_cf).append(contact_f.data(), n);
    contact_i.erase(contact_i.begin(), contact_i.begin() + static_cast<std::ptrdiff_t>(n));
    contact_j.erase(contact_j.begin(), contact_j.begin() + static_cast<std::ptrdiff_t>(n));
    contact_f.erase(contact_f.begin(), contact_f.begin() + static_cast<std::ptrdiff_t>(n));
  }
};

RunWriter::RunWriter(const std::string& path, const Simulation& sim, const std::string& scenario_path, const std::vector<std::string>& facts,
                     const std::vector<std::string>& warnings)
    : impl_(std::make_unique<Impl>(path)) {
  Impl& w = *impl_;
  w.file.open(w.partial_path, h5::File::Mode::create_swmr);
  h5::File& f = w.file;
  const Discs& d = sim.discs();
  const Bonds& b = sim.bonds();
  const Model& model = sim.model();
  w.n = d.size();
  w.m = b.size();
  w.divisions = model.assembly.division_names.size();

  for (const char* g : {"/meta", "/divisions", "/particles", "/supports", "/bonds", "/frames", "/series", "/cracks"})
    f.group(g);
  f.attr("/meta", "version", std::string(MDEM_VERSION));
  f.attr("/meta", "scenario", model.scenario_text);
  if (!scenario_path.empty()) f.attr("/meta", "scenario_path", scenario_path);
  f.attr("/meta", "scenario_name", model.name);
  f.attr("/meta", "seed", static_cast<int64_t>(model.settings.seed));
  f.attr("/meta", "dt", sim.dt());
  f.attr("/meta", "dt_criterion", sim.time_step().criterion);
  f.attr("/meta", "threads", static_cast<int64_t>(model.settings.threads));
  f.attr("/meta", "created", iso_now());
  f.attr("/meta", "thickness", model.assembly.thickness);
  if (sim.actuator_height() > 0.0) f.attr("/meta", "actuator_height", sim.actuator_height());
  f.attr("/meta", "end_time", model.settings.duration);
  f.attr("/meta", "complete", int64_t{0});
  f.attr("/meta", "status", std::string("running"));
  f.attr("/meta", "steps", int64_t{0});

  f.write_strings("/divisions/name", model.assembly.division_names);
  // The micro-parameters each division ran with, after any adaptation to the packing, disc size
  // and thickness (the model's, not the material file's).
  f.group("/divisions/micro");
  struct MicroField {
    const char* name;
    const char* units;
    const char* description;
    double Material::*field;
  };
  static constexpr MicroField kMicro[] = {
      {"density", "kg/m^3", "bulk density rho of the medium", &Material::density},
      {"packing_fraction", "1", "phi: discs get density rho/phi", &Material::packing_fraction},
      {"kn_contact", "N/m", "element spring normal stiffness k_n,e", &Material::kn_contact},
      {"ks_contact", "N/m", "element spring tangential stiffness k_s,e", &Material::ks_contact},
      {"kn_pore", "N/m", "pore-spring normal stiffness k_n,p", &Material::kn_pore},
      {"ks_pore", "N/m", "pore-spring tangential stiffness k_s,p", &Material::ks_pore},
      {"alpha", "1", "bonding range alpha of eq. 3", &Material::alpha},
      {"beta", "1", "critical strain beta of eq. 6 (tension onset)", &Material::beta},
      {"cohesion", "N", "cohesion C of eq. 7", &Material::cohesion},
      {"softening_opening", "m", "u_f: stretch at full separation of a softening pore-spring (0: brittle)",
       &Material::softening_opening},
      {"compression_peak_strain", "1", "eps_p: spring strain at the compressive peak of a pore-spring (0: linear)",
       &Material::compression_peak_strain},
      {"compression_shape", "1", "k of the pore-springs' compressive curve (Sargin, EC2 eq. 3.14)",
       &Material::compression_shape},
      {"pore_friction", "1", "mu of eq. 7", &Material::pore_friction},
      {"contact_friction", "1", "mu_c of the element springs", &Material::contact_friction},
      {"dashpot_ratio", "1", "dashpots as a fraction of critical", &Material::dashpot_ratio},
      {"bar_area", "m^2", "steel area of the bar line through the division's discs in the slice (0: plain)",
       &Material::bar_area},
      {"bar_yield", "Pa", "f_y of the bars", &Material::bar_yield},
      {"bar_modulus", "Pa", "E_s of the bars", &Material::bar_modulus},
  };
  for (const MicroField& mf : kMicro) {
    std::vector<double> v;
    for (const Material& mat : model.materials) v.push_back(mat.*(mf.field));
    const std::string path = std::string("/divisions/micro/") + mf.name;
    f.write(path, v);
    attach_doc(f, path, mf.units, std::string(mf.description) + ", per division (as run)");
  }
  if (!warnings.empty()) f.write_strings("/meta/warnings", warnings);
  if (!facts.empty()) f.write_strings("/meta/facts", facts);
  f.write_strings("/supports/name", model.assembly.support_names);
  std::vector<double> radius(w.n);
  for (std::size_t k = 0; k < w.n; ++k) radius[k] = d.kin[k].radius;
  f.write("/particles/radius", radius);
  f.write("/particles/mass", d.mass);
  f.write("/particles/division", std::vector<int32_t>(d.division.begin(), d.division.end()));
  f.write("/particles/support", std::vector<int32_t>(d.support.begin(), d.support.end()));
  const std::vector<std::array<double, 2>> initial = sim.initial_positions();
  std::vector<double> xz(2 * w.n);
  for (std::size_t k = 0; k < w.n; ++k) { xz[2 * k] = initial[k][0]; xz[2 * k + 1] = initial[k][1]; }
  f.write("/particles/initial_position", xz, {w.n, 2});
  std::vector<int32_t> index(w.n);
  for (std::size_t k = 0; k < w.n; ++k) index[k] = static_cast<int32_t>(k);
  f.write("/particles/index", index);  // run.xdmf's vertex cells: Xdmf3 readers need explicit connectivity
  const std::vector<std::array<int32_t, 2>> ends = sim.bond_ends();
  std::vector<int32_t> bond_i(w.m), bond_j(w.m), bond_division(w.m), conn(2 * w.m);
  for (std::size_t q = 0; q < w.m; ++q) {
    const auto [i, j] = ends[q];
    bond_i[q] = i; bond_j[q] = j;
    bond_division[q] = std::min(d.division[static_cast<std::size_t>(i)], d.division[static_cast<std::size_t>(j)]);
    conn[2 * q] = i; conn[2 * q + 1] = j;
  }
  f.write("/bonds/i", bond_i);
  f.write("/bonds/j", bond_j);
  f.write("/bonds/rest_length", b.rest_length);
  f.write("/bonds/division", bond_division);
  f.write("/bonds/connectivity", conn, {w.m, 2});

  using h5::Appendable;
  auto& S = w.sets;
  S.resize(s_first + kSeriesCount);
  S[f_time] = Appendable::create<double>(f, kSetPaths[f_time], {}, 64, false);
  S[f_pos] = Appendable::create<double>(f, kSetPaths[f_pos], {w.n, 2}, 1, true);
  S[f_vel] = Appendable::create<double>(f, kSetPaths[f_vel], {w.n, 2}, 1, true);
  S[f_rot] = Appendable::create<double>(f, kSetPaths[f_rot], {w.n}, 1, true);
  S[f_state] = Appendable::create<uint8_t>(f, kSetPaths[f_state], {w.m}, 1, true);
  S[f_bond_force] = Appendable::create<double>(f, kSetPaths[f_bond_force], {w.m}, 1, true);
  S[f_contact_offset] = Appendable::create<int64_t>(f, kSetPaths[f_contact_offset], {}, 64, false);
  S[f_ci] = Appendable::create<int32_t>(f, kSetPaths[f_ci], {}, kContactChunk, true);
  S[f_cj] = Appendable::create<int32_t>(f, kSetPaths[f_cj], {}, kContactChunk, true);
  S[f_cf] = Appendable::create<double>(f, kSetPaths[f_cf], {}, kContactChunk, true);
  S[s_ct] = Appendable::create<int64_t>(f, kSetPaths[s_ct], {}, 1024, false);
  S[s_cs] = Appendable::create<int64_t>(f, kSetPaths[s_cs], {}, 1024, false);
  S[s_div_t] = Appendable::create<int64_t>(f, kSetPaths[s_div_t], {w.divisions}, 1024, false);
  S[s_div_s] = Appendable::create<int64_t>(f, kSetPaths[s_div_s], {w.divisions}, 1024, false);
  S[k_time] = Appendable::create<double>(f, kSetPaths[k_time], {}, 4096, false);
  S[k_bond] = Appendable::create<int32_t>(f, kSetPaths[k_bond], {}, 4096, false);
  S[k_cause] = Appendable::create<uint8_t>(f, kSetPaths[k_cause], {}, 4096, false);
  S[k_x] = Appendable::create<double>(f, kSetPaths[k_x], {}, 4096, false);
  S[k_z] = Appendable::create<double>(f, kSetPaths[k_z], {}, 4096, false);
  for (std::size_t k = 0; k < kSeriesCount; ++k)
    S[s_first + k] = Appendable::create<double>(f, std::string("/series/") + kSeriesNames[k], {}, 1024, false);
  w.series_rows.resize(kSeriesCount);
  const int64_t zero = 0;
  S[f_contact_offset].append(&zero, 1);
  for (const DatasetDoc& doc : kDatasetDocs)
    if (f.exists(doc.path)) attach_doc(f, doc.path, doc.units, doc.description);  // /meta/warnings, /meta/facts are optional
  f.flush();
}

RunWriter::RunWriter(const std::string& path, Simulation& sim, const std::string& checkpoint_file, LoopState* loop)
    : impl_(std::make_unique<Impl>(path)) {
  Impl& w = *impl_;
  copy_file(checkpoint_file, w.partial_path, false);
  w.file.open(w.partial_path, h5::File::Mode::write);
  h5::File& f = w.file;
  const CheckpointInfo info = restore_checkpoint(f, sim);
  *loop = info.loop;
  w.n = sim.discs().size();
  w.m = sim.bonds().size();
  w.divisions = sim.model().assembly.division_names.size();
  w.series_rows.resize(kSeriesCount);
  w.open_sets();
  const auto paths = w.set_paths();
  for (std::size_t k = 0; k < paths.size(); ++k) {
    std::size_t at = 0;
    while (at < info.row_names.size() && info.row_names[at] != paths[k]) ++at;
    if (at == info.row_names.size()) throw std::runtime_error("damaged checkpoint: no row count for " + paths[k]);
    w.sets[k].truncate(static_cast<hsize_t>(info.rows[at]));
  }
  // The datasets must agree with each other and with the restored crack log.
  const auto offsets = f.read<int64_t>(kSetPaths[f_contact_offset]);
  const hsize_t frames = w.sets[f_time].rows();
  bool ok = offsets.size() == frames + 1 && !offsets.empty() && w.sets[f_ci].rows() == static_cast<hsize_t>(offsets.back()) &&
            w.sets[k_time].rows() == sim.cracks().size() && f.dims("/particles/radius") == std::vector<hsize_t>{w.n} &&
            f.dims("/bonds/i") == std::vector<hsize_t>{w.m};
  for (std::size_t k : {f_pos, f_vel, f_rot, f_state, f_bond_force}) ok = ok && w.sets[k].rows() == frames;
  for (std::size_t k = s_first; k < w.sets.size(); ++k) ok = ok && w.sets[k].rows() == w.sets[s_ct].rows();
  for (std::size_t k : {s_cs, s_div_t, s_div_s}) ok = ok && w.sets[k].rows() == w.sets[s_ct].rows();
  if (!ok) throw std::runtime_error("damaged checkpoint: the datasets do not match its row counts");
  w.contacts_written = offsets.back();
  w.cracks_written = sim.cracks().size();
  if (frames > 0) {
    const auto times = f.read<double>(kSetPaths[f_time]);
    if (times.back() == sim.time()) w.last_frame_step = sim.steps();
  }
  f.remove("/checkpoint");
  f.attr("/meta", "status", std::string("running"));
  f.attr("/meta", "resumes", f.attr_int("/meta", "resumes").value_or(0) + 1);
  f.attr("/meta", "threads", static_cast<int64_t>(sim.model().settings.threads));
  f.flush();
}

RunWriter::~RunWriter() { impl_->release_partial_lock(); }

const std::string& RunWriter::path() const { return impl_->final_path; }
int64_t RunWriter::last_frame_step() const { return impl_->last_frame_step; }

void RunWriter::write_frame(const Simulation& sim) {
  Impl& w = *impl_;
  const Discs& d = sim.discs();
  const Bonds& b = sim.bonds();
  const Contacts& c = sim.contacts();
  const double t = sim.time();
  w.go_live();
  w.set(f_time).append(&t, 1);
  w.scratch_d.resize(2 * w.n);
  for (std::size_t k = 0; k < w.n; ++k) { w.scratch_d[2 * k] = d.kin[k].x; w.scratch_d[2 * k + 1] = d.kin[k].z; }
  w.set(f_pos).append(w.scratch_d.data(), 1);
  for (std::size_t k = 0; k < w.n; ++k) { w.scratch_d[2 * k] = d.kin[k].vx; w.scratch_d[2 * k + 1] = d.kin[k].vz; }
  w.set(f_vel).append(w.scratch_d.data(), 1);
  w.set(f_rot).append(d.phi.data(), 1);
  w.set(f_state).append(b.state.data(), 1);
  sim.bond_normal_forces(w.scratch_d);
  for (double& f : w.scratch_d) f = -f;  // compression positive
  w.set(f_bond_force).append(w.scratch_d.data(), 1);
  const std::size_t before = w.contact_i.size();
  c.for_each([&](int32_t q, int32_t i, int32_t j) {
    if (!overlapping(d.kin[static_cast<std::size_t>(i)], d.kin[static_cast<std::size_t>(j)])) return;
    w.contact_i.push_back(i);
    w.contact_j.push_back(j);
    w.contact_f.push_back(sim.contact_normal_force(static_cast<std::size_t>(q), i));
  });
  w.contacts_written += static_cast<int64_t>(w.contact_i.size() - before);
  w.flush_contacts(false);
  w.set(f_contact_offset).append(&w.contacts_written, 1);
  w.last_frame_step = sim.steps();
  w.write_cracks(sim);
  w.flush_series();
  if (w.live) w.file.flush();  // what readers see: the run up to this frame
}

void RunWriter::write_series(const Simulation& sim, const Observables& o) {
  Impl& w = *impl_;
  const double row[] = {o.time, o.ground_acceleration, o.ground_displacement, o.base_shear, o.top_displacement,
                        o.kinetic_energy, o.strain_energy, o.platen_force, o.platen_displacement, o.lateral_strain,
                        o.fracture_work, o.base_vertical, o.actuator_force, o.actuator_displacement, o.crushing_work};
  static_assert(std::size(row) == kSeriesCount);
  for (std::size_t k = 0; k < kSeriesCount; ++k) w.series_rows[k].push_back(row[k]);
  w.rows_ct.push_back(o.cracks_tension);
  w.rows_cs.push_back(o.cracks_shear);
  for (const auto& dc : sim.division_cracks()) {
    w.rows_div_t.push_back(dc[0]);
    w.rows_div_s.push_back(dc[1]);
  }
  if (w.rows_ct.size() >= kSeriesBuffer) {
    w.go_live();
    w.flush_series();
    if (w.live) w.file.flush();
  }
}

void RunWriter::Impl::flush_series() {
  if (rows_ct.empty()) return;
  for (std::size_t k = 0; k < kSeriesCount; ++k) {
    set(s_first + k).append(series_rows[k].data(), series_rows[k].size());
    series_rows[k].clear();
  }
  set(s_ct).append(rows_ct.data(), rows_ct.size());
  set(s_cs).append(rows_cs.data(), rows_cs.size());
  if (divisions > 0) {
    set(s_div_t).append(rows_div_t.data(), rows_ct.size());
    set(s_div_s).append(rows_div_s.data(), rows_ct.size());
  }
  rows_ct.clear(); rows_cs.clear(); rows_div_t.clear(); rows_div_s.clear();
}

void RunWriter::write_cracks(const Simulation& sim) { impl_->write_cracks(sim); }

void RunWriter::Impl::write_cracks(const Simulation& sim) {
  const auto& cracks = sim.cracks();
  if (cracks_written >= cracks.size()) return;
  std::vector<double> t, x, z;
  std::vector<int32_t> bond;
  std::vector<uint8_t> cause;
  for (std::size_t k = cracks_written; k < cracks.size(); ++k) {
    t.push_back(cracks[k].time); bond.push_back(cracks[k].bond); cause.push_back(cracks[k].cause);
    x.push_back(cracks[k].x); z.push_back(cracks[k].z);
  }
  set(k_time).append(t.data(), t.size());
  set(k_bond).append(bond.data(), bond.size());
  set(k_cause).append(cause.data(), cause.size());
  set(k_x).append(x.data(), x.size());
  set(k_z).append(z.data(), z.size());
  cracks_written = cracks.size();
}

void RunWriter::checkpoint(const Simulation& sim, const LoopState& loop) {
  Impl& w = *impl_;
  w.write_cracks(sim);
  w.flush_series();
  w.flush_contacts(true);
  const std::vector<int64_t> rows = w.set_rows();
  w.close_sets();
  w.file.close();  // now NAME.partial is whole and consistent on disk (and out of SWMR mode)
  w.live = false;
  const std::string tmp = w.checkpoint_path + ".tmp";
  try {
    copy_file(w.partial_path, tmp, false);
    {
      h5::File c(tmp, h5::File::Mode::write);
      c.attr("/meta", "steps", static_cast<int64_t>(sim.steps()));
      save_checkpoint(c, sim, loop, w.set_paths(), rows);
      c.attr("/meta", "status", std::string("checkpoint"));
      c.close();
    }
    sync_file(tmp);
    durable_rename(tmp, w.checkpoint_path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  // Unlocked: readers following the run hold shared locks. Live again at the next append.
  w.file.open(w.partial_path, h5::File::Mode::write_unlocked);
  w.hold_partial_lock();
  w.file.attr("/meta", "steps", static_cast<int64_t>(sim.steps()));
  w.open_sets();
}

void RunWriter::checkpoint_in_place(const Simulation& sim, const LoopState& loop) {
  Impl& w = *impl_;
  w.write_cracks(sim);
  w.flush_series();
  w.flush_contacts(true);
  w.end_live();
  save_checkpoint(w.file, sim, loop, w.set_paths(), w.set_rows());
}

void RunWriter::finish(const Simulation& sim, const std::string& status, bool complete, double step_loop_seconds) {
  Impl& w = *impl_;
  w.write_cracks(sim);
  w.flush_series();
  w.flush_contacts(true);
  w.end_live();
  h5::File& f = w.file;
  f.attr("/meta", "steps", static_cast<int64_t>(sim.steps()));
  f.attr("/meta", "status", status);
  f.attr("/meta", "complete", static_cast<int64_t>(complete ? 1 : 0));
  f.attr("/meta", "step_loop_seconds", reproducible_output() ? 0.0 : step_loop_seconds);
  f.attr("/meta", "mean_interactions", sim.mean_interactions());
  f.attr("/meta", "neighbour_rebuilds", static_cast<int64_t>(sim.neighbour_rebuilds()));
  f.attr("/meta", "lost_discs", static_cast<int64_t>(sim.lost_discs().size()));
  if (f.exists("/meta/lost_discs")) f.remove("/meta/lost_discs");  // written by the run this one resumes
  if (!sim.lost_discs().empty()) {
    std::vector<std::string> lines;
    for (const LostDisc& l : sim.lost_discs()) {
      char line[200];
      std::snprintf(line, sizeof line, "disc %d (%s) left the model's bounds at t = %.6g s and was frozen at (%.4g, %.4g) m",
                    l.disc, sim.model().assembly.division_names[sim.discs().division[static_cast<std::size_t>(l.disc)]].c_str(),
                    l.time, l.x, l.z);
      lines.push_back(line);
    }
    f.write_strings("/meta/lost_discs", lines);
    attach_doc(f, "/meta/lost_discs");
  }
  write_frame_views(f);
  // Close every dataset before the file, then make the name final.
  w.close_sets();
  w.sets.clear();
  f.close();
  sync_file(w.partial_path);
  durable_rename(w.partial_path, w.final_path);
  w.release_partial_lock();
  std::remove(w.checkpoint_path.c_str());
  std::filesystem::path xdmf = w.final_path;
  xdmf.replace_extension(".xdmf");
  try {
    write_xdmf(w.final_path, xdmf.string());
  } catch (const std::exception& e) {  // run.h5 is whole; only the ParaView companion is missing
    w.warnings.push_back(e.what());
  }
}

void RunWriter::materials(const std::vector<std::string>& names, const std::vector<std::string>& properties) {
  impl_->end_live();
  h5::File& f = impl_->file;
  for (const auto& [path, v] : {std::pair{"/divisions/material", &names}, std::pair{"/divisions/properties", &properties}}) {
    if (v->empty()) continue;
    f.write_strings(path, *v);
    attach_doc(f, path);
  }
}

void RunWriter::meta(const std::string& key, const std::string& value) {
  impl_->end_live();
  impl_->file.attr("/meta", key, value);
}

const std::vector<std::string>& RunWriter::warnings() const { return impl_->warnings; }

void RunWriter::abandon() noexcept {
  Impl& w = *impl_;
  for (auto& s : w.sets) {
    try { s.close(); } catch (...) {}
  }
  w.sets.clear();
  try { w.file.close(); } catch (...) {}
  w.live = false;
  w.release_partial_lock();
  std::remove((w.checkpoint_path + ".tmp").c_str());
}

void write_xdmf(const std::string& h5_path, const std::string& xdmf_path) {
  std::vector<hsize_t> pos, bst;
  std::vector<double> times;
  std::vector<std::string> divisions;
  bool views = true;
  try {
    const h5::File f(h5_path, h5::File::Mode::read);
    if (f.exists("/frames/position")) pos = f.dims("/frames/position");
    if (f.exists("/frames/bond_state")) bst = f.dims("/frames/bond_state");
    if (!pos.empty() && pos[0] > 0) times = f.read<double>("/frames/time");
    if (f.exists("/divisions/name")) divisions = f.read_strings("/divisions/name");
    for (std::size_t fr = 0; fr < times.size() && views; ++fr) views = f.exists(view_path("position", fr));
  } catch (const h5::Error&) {
    throw std::runtime_error("cannot open " + h5_path + " to describe it in XDMF");
  }
  if (!views) throw std::runtime_error(h5_path + " has no /xdmf frame views to describe in XDMF");
  const std::size_t frames = pos.empty() ? 0 : pos[0];  // the datasets' first dimension
  const std::size_t timed = std::min(frames, times.size());
  const hsize_t n = pos.size() > 1 ? pos[1] : 0;
  const hsize_t m = bst.size() > 1 ? bst[1] : 0;
  const std::string h5 = std::filesystem::path(h5_path).filename().string();

  // Every array is a whole dataset (no HyperSlab items: ParaView 5.11's XDMF3 readers crash on
  // them, and its legacy reader cannot cache their geometry), with a unique path per frame.
  auto hdf_item = [&](pugi::xml_node parent, const std::string& dataset, const std::string& dims,
                      const char* number, int precision) {
    pugi::xml_node d = parent.append_child("DataItem");
    d.append_attribute("Dimensions") = dims.c_str();
    d.append_attribute("NumberType") = number;
    d.append_attribute("Precision") = precision;
    d.append_attribute("Format") = "HDF";
    d.text() = (h5 + ":" + dataset).c_str();
  };
  const std::string dims_n = std::to_string(n), dims_n2 = std::to_string(n) + " 2";
  const std::string dims_m = std::to_string(m), dims_m2 = std::to_string(m) + " 2";
  auto attribute = [](pugi::xml_node grid, const char* name, const char* type, const char* center) {
    pugi::xml_node a = grid.append_child("Attribute");
    a.append_attribute("Name") = name;
    a.append_attribute("AttributeType") = type;
    a.append_attribute("Center") = center;
    return a;
  };
  auto frame_grid = [&](pugi::xml_node collection, const std::string& name, std::size_t fr) {
    pugi::xml_node g = collection.append_child("Grid");
    g.append_attribute("Name") = (name + "_" + std::to_string(fr)).c_str();
    g.append_attribute("GridType") = "Uniform";
    // All 17 digits: frames 1e-7 s apart at 40 s are two time steps, not one.
    char t[32];
    std::snprintf(t, sizeof t, "%.17g", times[fr]);
    g.append_child("Time").append_attribute("Value") = t;
    return g;
  };
  auto topology = [](pugi::xml_node grid, const char* type, hsize_t elements, const char* nodes) {
    pugi::xml_node t = grid.append_child("Topology");
    t.append_attribute("TopologyType") = type;
    t.append_attribute("NumberOfElements") = std::to_string(elements).c_str();
    t.append_attribute("NodesPerElement") = nodes;
    return t;
  };
  auto geometry = [&](pugi::xml_node grid, std::size_t fr) {
    pugi::xml_node geo = grid.append_child("Geometry");
    geo.append_attribute("GeometryType") = "XY";
    hdf_item(geo, view_path("position", fr), dims_n2, "Float", 8);
  };
  auto collection = [](pugi::xml_node domain, const char* name) {
    pugi::xml_node c = domain.append_child("Grid");
    c.append_attribute("Name") = name;
    c.append_attribute("GridType") = "Collection";
    c.append_attribute("CollectionType") = "Temporal";
    return c;
  };

  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  pugi::xml_node xdmf = doc.append_child("Xdmf");
  xdmf.append_attribute("Version") = "3.0";
  pugi::xml_node domain = xdmf.append_child("Domain");
  // The names behind the `division` numbers, as in /divisions/name: "0 wall; 1 footing".
  std::string names;
  for (std::size_t k = 0; k < divisions.size(); ++k)
    names += (k ? "; " : "") + std::to_string(k) + " " + divisions[k];
  pugi::xml_node info = domain.append_child("Information");
  info.append_attribute("Name") = "division";
  info.append_attribute("Value") = names.c_str();
  pugi::xml_node discs = collection(domain, "discs");
  for (std::size_t fr = 0; fr < timed; ++fr) {
    pugi::xml_node g = frame_grid(discs, "discs", fr);
    // One vertex cell per disc (Xdmf3 readers make no cells of a Polyvertex without connectivity).
    hdf_item(topology(g, "Polyvertex", n, "1"), "/particles/index", dims_n, "Int", 4);
    geometry(g, fr);
    hdf_item(attribute(g, "radius", "Scalar", "Node"), "/particles/radius", dims_n, "Float", 8);
    hdf_item(attribute(g, "division", "Scalar", "Node"), "/particles/division", dims_n, "Int", 4);
    hdf_item(attribute(g, "velocity", "Vector", "Node"), view_path("velocity", fr), dims_n2, "Float", 8);
    hdf_item(attribute(g, "rotation", "Scalar", "Node"), view_path("rotation", fr), dims_n, "Float", 8);
  }
  if (m > 0) {
    pugi::xml_node springs = collection(domain, "pore_springs");
    for (std::size_t fr = 0; fr < timed; ++fr) {
      pugi::xml_node g = frame_grid(springs, "pore_springs", fr);
      hdf_item(topology(g, "Polyline", m, "2"), "/bonds/connectivity", dims_m2, "Int", 4);
      geometry(g, fr);
      hdf_item(attribute(g, "state", "Scalar", "Cell"), view_path("bond_state", fr), dims_m, "UChar", 1);
      hdf_item(attribute(g, "normal_force", "Scalar", "Cell"), view_path("bond_normal_force", fr), dims_m, "Float", 8);
      hdf_item(attribute(g, "division", "Scalar", "Cell"), "/bonds/division", dims_m, "Int", 4);
    }
  }
  const std::string tmp = xdmf_path + ".partial";
  if (!doc.save_file(tmp.c_str(), " ", pugi::format_default, pugi::encoding_utf8))
    throw std::runtime_error("cannot write " + xdmf_path);
  std::filesystem::rename(tmp, xdmf_path);
}

}  // namespace mdem::solver
