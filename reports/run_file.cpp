// RunFile: reads run.h5 through h5/file.hpp, checking names and shapes against docs/output.md.
#include "reports/run_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "h5/file.hpp"
#include "mdem/input_error.hpp"

namespace mdem::reports {

// The checks of the output contract over the one HDF5 layer (h5/file.hpp): every failure
// becomes one InputError line "run.h5: what".
struct RunFile::Impl {
  std::string path;
  h5::File file;
  std::optional<std::vector<double>> series_time;
  std::optional<CrackEvents> cracks;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(path + ": " + what); }

  // Runs an h5 read, turning its failure into this file's InputError.
  template <class F>
  auto guarded(F&& read) const {
    try {
      return read();
    } catch (const h5::Error& e) {
      fail(e.what());
    }
  }

  bool exists(const std::string& name) const { return file.exists(name); }

  void require(const std::string& name) const {
    if (!exists(name)) fail("missing dataset " + name);
  }

  std::vector<hsize_t> dims(const std::string& name) const {
    require(name);
    return guarded([&] { return file.dims(name); });
  }

  // A whole dataset converted to T.
  template <class T>
  std::vector<T> read_all(const std::string& name) const {
    require(name);
    return guarded([&] { return file.read<T>(name); });
  }

  // The block start..start+count of a dataset.
  template <class T>
  std::vector<T> read_block(const std::string& name, const std::vector<hsize_t>& start,
                            const std::vector<hsize_t>& count) const {
    require(name);
    return guarded([&] { return file.read_block<T>(name, start, count); });
  }

  std::vector<std::string> read_strings(const std::string& name) const {
    require(name);
    return guarded([&] { return file.read_strings(name); });
  }
};

RunFile::RunFile(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path) {
  Impl& im = *impl_;
  im.path = path;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) im.fail("cannot open: no such file");
  if (std::filesystem::is_directory(path, ec)) im.fail("not an HDF5 file (a directory)");
  if (!h5::is_hdf5(path)) im.fail("not an HDF5 file");
  try {
    im.file.open(path, h5::File::Mode::read);
  } catch (const h5::Error&) {
    im.fail("cannot open as HDF5 (damaged or still being written?)");
  }

  // The reader is lenient with metadata (absent or of the wrong kind: the default stays)
  // and strict with the datasets it draws from.
  if (im.exists("/meta")) {
    {
      const h5::File& m = im.file;
      auto s = [&](const char* n, std::string& out) {
        if (auto v = m.attr_string("/meta", n)) out = *v;
      };
      auto i64 = [&](const char* n, int64_t& out) {
        if (auto v = m.attr_int("/meta", n)) out = *v;
      };
      auto dbl = [&](const char* n, double& out) {
        if (auto v = m.attr_double("/meta", n)) out = *v;
      };
      s("version", meta_.version);
      s("scenario", meta_.scenario);
      s("scenario_name", meta_.scenario_name);
      s("dt_criterion", meta_.dt_criterion);
      s("created", meta_.created);
      s("status", meta_.status);
      i64("seed", meta_.seed);
      i64("steps", meta_.steps);
      i64("threads", meta_.threads);
      dbl("dt", meta_.dt);
      dbl("thickness", meta_.thickness);
      dbl("end_time", meta_.end_time);
      dbl("step_loop_seconds", meta_.step_loop_seconds);
      dbl("mean_interactions", meta_.mean_interactions);
      dbl("actuator_height", meta_.actuator_height);
      if (auto v = m.attr_int("/meta", "complete")) {
        meta_.complete = *v != 0;
        meta_.has_complete = true;
      }
    }
  }

  // Static model. Shapes are checked here so that later reads can trust N, M and F.
  auto expect_shape = [&](const std::string& name, std::vector<hsize_t> want) {
    std::vector<hsize_t> got = im.dims(name);
    auto fmt = [](const std::vector<hsize_t>& v) {
      std::string s = "[";
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (k) s += ',';
        s += std::to_string(v[k]);
      }
      return s + "]";
    };
    if (got != want) im.fail(name + " has shape " + fmt(got) + ", expected " + fmt(want));
  };

  division_names_ = im.read_strings("/divisions/name");
  for (auto [path, into] : {std::pair{"/divisions/material", &division_materials_},
                            std::pair{"/divisions/properties", &division_properties_}})
    if (im.exists(path)) {
      *into = im.read_strings(path);
      if (into->size() != division_names_.size()) im.fail(std::string(path) + " does not have one entry per division");
    }
  for (const char* name : {"kn_pore", "ks_pore", "kn_contact", "beta", "cohesion", "softening_opening", "density", "bar_area"}) {
    const std::string path = std::string("/divisions/micro/") + name;
    if (!im.exists(path)) continue;
    expect_shape(path, {division_names_.size()});
    division_micro_.emplace_back(name, im.read_all<double>(path));
  }
  if (im.exists("/meta/warnings")) meta_.warnings = im.read_strings("/meta/warnings");
  if (im.exists("/meta/facts")) meta_.facts = im.read_strings("/meta/facts");
  if (im.exists("/meta/lost_discs")) meta_.lost = im.read_strings("/meta/lost_discs");
  radius_ = im.read_all<double>("/particles/radius");
  const hsize_t N = radius_.size();
  if (im.dims("/particles/radius").size() != 1) im.fail("/particles/radius must be one-dimensional");
  expect_shape("/particles/division", {N});
  division_ = im.read_all<int32_t>("/particles/division");
  expect_shape("/particles/initial_position", {N, 2});
  initial_position_ = im.read_all<double>("/particles/initial_position");
  for (std::size_t k = 0; k < initial_position_.size(); ++k)
    if (!std::isfinite(initial_position_[k]))
      im.fail("/particles/initial_position holds " + std::to_string(initial_position_[k]) + " for disc " +
              std::to_string(k / 2) + "; the run is not valid");
  if (im.exists("/particles/mass")) {
    expect_shape("/particles/mass", {N});
    mass_ = im.read_all<double>("/particles/mass");
  }
  if (im.exists("/particles/support")) {
    expect_shape("/particles/support", {N});
    support_ = im.read_all<int32_t>("/particles/support");
  } else {
    support_.assign(N, 0);
  }
  if (im.exists("/supports/name")) support_names_ = im.read_strings("/supports/name");
  for (int32_t d : division_)
    if (d < 0 || static_cast<std::size_t>(d) >= division_names_.size())
      im.fail("/particles/division holds " + std::to_string(d) + ", outside /divisions/name [" +
              std::to_string(division_names_.size()) + "]");

  bond_i_ = im.read_all<int32_t>("/bonds/i");
  const hsize_t M = bond_i_.size();
  expect_shape("/bonds/j", {M});
  bond_j_ = im.read_all<int32_t>("/bonds/j");
  expect_shape("/bonds/division", {M});
  bond_division_ = im.read_all<int32_t>("/bonds/division");
  for (std::size_t b = 0; b < M; ++b) {
    if (bond_i_[b] < 0 || bond_j_[b] < 0 || static_cast<hsize_t>(bond_i_[b]) >= N ||
        static_cast<hsize_t>(bond_j_[b]) >= N)
      im.fail("/bonds/i, /bonds/j: bond " + std::to_string(b) + " names a disc outside /particles [" +
              std::to_string(N) + "]");
    if (bond_division_[b] < 0 || static_cast<std::size_t>(bond_division_[b]) >= division_names_.size())
      im.fail("/bonds/division holds " + std::to_string(bond_division_[b]) + ", outside /divisions/name");
  }
  if (im.exists("/bonds/rest_length")) {
    expect_shape("/bonds/rest_length", {M});
    bond_rest_length_ = im.read_all<double>("/bonds/rest_length");
  } else {
    bond_rest_length_.resize(M);
    for (std::size_t b = 0; b < M; ++b) {
      const double dx = initial_position_[2 * bond_j_[b]] - initial_position_[2 * bond_i_[b]];
      const double dz = initial_position_[2 * bond_j_[b] + 1] - initial_position_[2 * bond_i_[b] + 1];
      bond_rest_length_[b] = std::hypot(dx, dz);
    }
  }

  // Frames are appended one dataset at a time; a run stopped between two appends leaves
  // some datasets one frame longer. F is the number of frames complete in all of them.
  frame_time_ = im.read_all<double>("/frames/time");
  std::vector<hsize_t> pd = im.dims("/frames/position");
  if (pd.size() != 3 || pd[1] != N || pd[2] != 2)
    im.fail("/frames/position must have shape [F," + std::to_string(N) + ",2]");
  std::vector<hsize_t> bd = im.dims("/frames/bond_state");
  if (bd.size() != 2 || bd[1] != M) im.fail("/frames/bond_state must have shape [F," + std::to_string(M) + "]");
  std::size_t F = std::min<std::size_t>({frame_time_.size(), pd[0], bd[0]});
  if (im.exists("/frames/velocity")) {
    std::vector<hsize_t> vd = im.dims("/frames/velocity");
    if (vd.size() != 3 || vd[1] != N || vd[2] != 2)
      im.fail("/frames/velocity must have shape [F," + std::to_string(N) + ",2]");
    F = std::min<std::size_t>(F, vd[0]);
  }
  if (im.exists("/frames/bond_normal_force")) {
    std::vector<hsize_t> fd = im.dims("/frames/bond_normal_force");
    if (fd.size() != 2 || fd[1] != M)
      im.fail("/frames/bond_normal_force must have shape [F," + std::to_string(M) + "]");
    F = std::min<std::size_t>(F, fd[0]);
  }
  frame_time_.resize(F);

  // The crack table is part of the contract; check it now so that a missing piece is
  // reported at open, not halfway through writing a report.
  for (const char* name : {"/cracks/time", "/cracks/bond", "/cracks/cause", "/cracks/x", "/cracks/z"})
    im.require(name);
}

RunFile::~RunFile() = default;
RunFile::RunFile(RunFile&&) noexcept = default;
RunFile& RunFile::operator=(RunFile&&) noexcept = default;

std::vector<double> RunFile::frame_position(std::size_t f) const {
  std::vector<double> x = impl_->read_block<double>("/frames/position", {f, 0, 0}, {1, particle_count(), 2});
  // A NaN position passes every comparison a damage measure makes ("no crack opened, no drift"):
  // a run whose discs are not anywhere is refused, not reported as undamaged.
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!std::isfinite(x[k]))
      impl_->fail("/frames/position: frame " + std::to_string(f) + " (t = " +
                  (f < frame_time_.size() ? std::to_string(frame_time_[f]) : std::string("?")) + " s) holds " +
                  std::to_string(x[k]) + " for disc " + std::to_string(k / 2) +
                  "; the run is not valid (mdem report does not assess it)");
  return x;
}

std::vector<uint8_t> RunFile::frame_bond_state(std::size_t f) const {
  return impl_->read_block<uint8_t>("/frames/bond_state", {f, 0}, {1, bond_count()});
}

bool RunFile::has_frame_velocity() const {
  return impl_->exists("/frames/velocity");
}

std::vector<double> RunFile::frame_velocity(std::size_t f) const {
  if (!has_frame_velocity()) return {};
  return impl_->read_block<double>("/frames/velocity", {f, 0, 0}, {1, particle_count(), 2});
}

bool RunFile::has_frame_bond_normal_force() const {
  return impl_->exists("/frames/bond_normal_force");
}

std::vector<double> RunFile::frame_bond_normal_force(std::size_t f) const {
  if (!has_frame_bond_normal_force()) return {};
  return impl_->read_block<double>("/frames/bond_normal_force", {f, 0}, {1, bond_count()});
}

bool RunFile::has_frame_contacts() const {
  return impl_->exists("/frames/contact_offset") && impl_->exists("/frames/contact_i") &&
         impl_->exists("/frames/contact_j") && impl_->exists("/frames/contact_normal_force");
}

FrameContacts RunFile::frame_contacts(std::size_t f) const {
  FrameContacts out;
  if (!has_frame_contacts()) return out;
  const Impl& im = *impl_;
  std::vector<hsize_t> od = im.dims("/frames/contact_offset");
  if (od.size() != 1 || od[0] < f + 2) return out;  // frame's contacts not (yet) indexed
  std::vector<int64_t> off = im.read_block<int64_t>("/frames/contact_offset", {f}, {2});
  std::vector<hsize_t> cd = im.dims("/frames/contact_i");
  if (off[0] < 0 || off[1] < off[0] || cd.size() != 1 || static_cast<hsize_t>(off[1]) > cd[0])
    im.fail("/frames/contact_offset[" + std::to_string(f) + "] points outside /frames/contact_i");
  const hsize_t start = static_cast<hsize_t>(off[0]);
  const hsize_t count = static_cast<hsize_t>(off[1] - off[0]);
  for (const char* name : {"/frames/contact_j", "/frames/contact_normal_force"}) {
    std::vector<hsize_t> d = im.dims(name);
    if (d.size() != 1 || d[0] < start + count)
      im.fail(std::string(name) + " is shorter than /frames/contact_offset says");
  }
  out.i = im.read_block<int32_t>("/frames/contact_i", {start}, {count});
  out.j = im.read_block<int32_t>("/frames/contact_j", {start}, {count});
  out.normal_force = im.read_block<double>("/frames/contact_normal_force", {start}, {count});
  const auto N = static_cast<int32_t>(particle_count());
  for (std::size_t k = 0; k < out.i.size(); ++k)
    if (out.i[k] < 0 || out.j[k] < 0 || out.i[k] >= N || out.j[k] >= N)
      im.fail("/frames/contact_i, contact_j name a disc outside /particles");
  return out;
}

bool RunFile::has_series(const std::string& name) const {
  return impl_->exists("/series/time") && impl_->exists("/series/" + name);
}

const std::vector<double>& RunFile::series_time() const {
  if (!impl_->series_time) {
      impl_->series_time = impl_->exists("/series/time")
                             ? impl_->read_all<double>("/series/time")
                             : std::vector<double>{};
  }
  return *impl_->series_time;
}

std::vector<double> RunFile::series(const std::string& name) const {
  const std::vector<double>& t = series_time();
  const std::string full = "/series/" + name;
  if (!impl_->exists("/series/time")) impl_->fail("missing dataset /series/time");
  std::vector<hsize_t> d = impl_->dims(full);
  if (d.size() != 1) impl_->fail(full + " must be one-dimensional [S]");
  std::vector<double> v = impl_->read_all<double>(full);
  v.resize(std::min(v.size(), t.size()));
  return v;
}

std::vector<double> RunFile::series_matrix(const std::string& name, std::size_t& columns) const {
  const std::vector<double>& t = series_time();
  const std::string full = "/series/" + name;
  std::vector<hsize_t> d = impl_->dims(full);
  if (d.size() != 2) impl_->fail(full + " must be two-dimensional [S,D]");
  columns = static_cast<std::size_t>(d[1]);
  std::vector<double> v = impl_->read_all<double>(full);
  v.resize(std::min<std::size_t>(v.size(), t.size() * columns));
  return v;
}

const CrackEvents& RunFile::cracks() const {
  if (!impl_->cracks) {
      const Impl& im = *impl_;
    CrackEvents c;
    c.time = im.read_all<double>("/cracks/time");
    c.bond = im.read_all<int32_t>("/cracks/bond");
    c.cause = im.read_all<uint8_t>("/cracks/cause");
    c.x = im.read_all<double>("/cracks/x");
    c.z = im.read_all<double>("/cracks/z");
    // Appended one dataset at a time, like the frames: keep the rows complete in all five.
    const std::size_t K = std::min({c.time.size(), c.bond.size(), c.cause.size(), c.x.size(), c.z.size()});
    c.time.resize(K);
    c.bond.resize(K);
    c.cause.resize(K);
    c.x.resize(K);
    c.z.resize(K);
    for (std::size_t k = 0; k < K; ++k)
      if (c.bond[k] < 0 || static_cast<std::size_t>(c.bond[k]) >= bond_count())
        im.fail("/cracks/bond[" + std::to_string(k) + "] = " + std::to_string(c.bond[k]) +
                " is outside /bonds [" + std::to_string(bond_count()) + "]");
    impl_->cracks = std::move(c);
  }
  return *impl_->cracks;
}

std::vector<double> RunFile::division_micro(const std::string& name) const {
  for (const auto& [k, v] : division_micro_)
    if (k == name) return v;
  return {};
}

}  // namespace mdem::reports
