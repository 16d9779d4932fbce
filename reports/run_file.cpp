// RunFile: reads run.h5 through the HDF5 C API, checking names and shapes against docs/output.md.
#include "reports/run_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "mdem/input_error.hpp"

namespace mdem::reports {
namespace {

// Silences HDF5's automatic error stack printing for one call into RunFile and restores
// whatever the process had before, so a solver in the same process keeps its setting.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

}  // namespace

struct RunFile::Impl {
  std::string path;
  Handle file;
  std::optional<std::vector<double>> series_time;
  std::optional<CrackEvents> cracks;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(path + ": " + what); }

  // True when every component of the absolute `name` exists as a link.
  bool exists(const std::string& name) const {
    std::size_t pos = 1;
    while (true) {
      std::size_t next = name.find('/', pos);
      std::string prefix = name.substr(0, next);
      if (H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      if (next == std::string::npos) return true;
      pos = next + 1;
    }
  }

  Handle open_dataset(const std::string& name) const {
    if (!exists(name)) fail("missing dataset " + name);
    hid_t d = H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT);
    if (d < 0) fail(name + " is not a dataset");
    return Handle(d, H5Dclose);
  }

  std::vector<hsize_t> dims(const std::string& name) const {
    Handle d = open_dataset(name);
    return dims_of(d, name);
  }

  std::vector<hsize_t> dims_of(const Handle& d, const std::string& name) const {
    Handle space(H5Dget_space(d.get()), H5Sclose);
    int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail("cannot read the shape of " + name);
    std::vector<hsize_t> out(static_cast<std::size_t>(rank));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), out.data(), nullptr);
    return out;
  }

  // Reads a whole dataset converted to the memory type of T.
  template <class T>
  std::vector<T> read_all(const std::string& name, hid_t memtype) const {
    Handle d = open_dataset(name);
    std::vector<hsize_t> shape = dims_of(d, name);
    hsize_t n = 1;
    for (hsize_t s : shape) n *= s;
    std::vector<T> out(static_cast<std::size_t>(n));
    if (n > 0 && H5Dread(d.get(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail("cannot read " + name + " as a number array");
    return out;
  }

  // Reads the block start..start+count of a dataset.
  template <class T>
  std::vector<T> read_block(const std::string& name, hid_t memtype, const std::vector<hsize_t>& start,
                            const std::vector<hsize_t>& count) const {
    Handle d = open_dataset(name);
    Handle space(H5Dget_space(d.get()), H5Sclose);
    hsize_t n = 1;
    for (hsize_t c : count) n *= c;
    std::vector<T> out(static_cast<std::size_t>(n));
    if (n == 0) return out;
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0)
      fail("cannot select a block of " + name);
    Handle mem(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
    if (H5Dread(d.get(), memtype, mem.get(), space.get(), H5P_DEFAULT, out.data()) < 0)
      fail("cannot read " + name);
    return out;
  }

  std::vector<std::string> read_strings(const std::string& name) const {
    Handle d = open_dataset(name);
    Handle ftype(H5Dget_type(d.get()), H5Tclose);
    if (H5Tget_class(ftype.get()) != H5T_STRING) fail(name + " is not a string dataset");
    std::vector<hsize_t> shape = dims_of(d, name);
    hsize_t n = 1;
    for (hsize_t s : shape) n *= s;
    std::vector<std::string> out;
    if (n == 0) return out;
    Handle space(H5Dget_space(d.get()), H5Sclose);
    if (H5Tis_variable_str(ftype.get()) > 0) {
      Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_cset(mem.get(), H5Tget_cset(ftype.get()));  // UTF-8 and ASCII do not convert
      H5Tset_size(mem.get(), H5T_VARIABLE);
      std::vector<char*> buf(static_cast<std::size_t>(n), nullptr);
      if (H5Dread(d.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        fail("cannot read " + name);
      for (char* s : buf) out.emplace_back(s ? s : "");
      H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, buf.data());
    } else {
      std::size_t size = H5Tget_size(ftype.get());
      Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_cset(mem.get(), H5Tget_cset(ftype.get()));  // UTF-8 and ASCII do not convert
      H5Tset_size(mem.get(), size);
      std::vector<char> buf(static_cast<std::size_t>(n) * size, '\0');
      if (H5Dread(d.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        fail("cannot read " + name);
      for (hsize_t k = 0; k < n; ++k) {
        std::string s(buf.data() + k * size, size);
        s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
        while (!s.empty() && s.back() == ' ') s.pop_back();
        out.push_back(s);
      }
    }
    return out;
  }

  // One /meta attribute; nullopt when absent or of the wrong kind (the reader is lenient
  // with metadata and strict with the datasets it draws from).
  std::optional<std::string> attr_string(hid_t obj, const char* name) const {
    if (H5Aexists(obj, name) <= 0) return std::nullopt;
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    Handle ftype(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(ftype.get()) != H5T_STRING) return std::nullopt;
    if (H5Tis_variable_str(ftype.get()) > 0) {
      Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_cset(mem.get(), H5Tget_cset(ftype.get()));  // UTF-8 and ASCII do not convert
      H5Tset_size(mem.get(), H5T_VARIABLE);
      char* s = nullptr;
      if (H5Aread(a.get(), mem.get(), &s) < 0) return std::nullopt;
      std::string out = s ? s : "";
      Handle space(H5Aget_space(a.get()), H5Sclose);
      H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, &s);
      return out;
    }
    std::size_t size = H5Tget_size(ftype.get());
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_cset(mem.get(), H5Tget_cset(ftype.get()));  // UTF-8 and ASCII do not convert
    H5Tset_size(mem.get(), size);
    std::string buf(size, '\0');
    if (H5Aread(a.get(), mem.get(), buf.data()) < 0) return std::nullopt;
    buf.erase(std::find(buf.begin(), buf.end(), '\0'), buf.end());
    return buf;
  }

  template <class T>
  std::optional<T> attr_number(hid_t obj, const char* name, hid_t memtype) const {
    if (H5Aexists(obj, name) <= 0) return std::nullopt;
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    Handle ftype(H5Aget_type(a.get()), H5Tclose);
    H5T_class_t c = H5Tget_class(ftype.get());
    if (c != H5T_INTEGER && c != H5T_FLOAT) return std::nullopt;
    Handle space(H5Aget_space(a.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
    T v{};
    if (H5Aread(a.get(), memtype, &v) < 0) return std::nullopt;
    return v;
  }
};

RunFile::RunFile(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path) {
  QuietHdf5 quiet;
  Impl& im = *impl_;
  im.path = path;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) im.fail("cannot open: no such file");
  if (std::filesystem::is_directory(path, ec)) im.fail("not an HDF5 file (a directory)");
  if (H5Fis_hdf5(path.c_str()) <= 0) im.fail("not an HDF5 file");
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) im.fail("cannot open as HDF5 (damaged or still being written?)");
  im.file = Handle(f, H5Fclose);

  if (im.exists("/meta")) {
    Handle g(H5Oopen(f, "/meta", H5P_DEFAULT), H5Oclose);
    if (g.valid()) {
      hid_t m = g.get();
      auto s = [&](const char* n, std::string& out) {
        if (auto v = im.attr_string(m, n)) out = *v;
      };
      auto i64 = [&](const char* n, int64_t& out) {
        if (auto v = im.attr_number<int64_t>(m, n, H5T_NATIVE_INT64)) out = *v;
      };
      auto dbl = [&](const char* n, double& out) {
        if (auto v = im.attr_number<double>(m, n, H5T_NATIVE_DOUBLE)) out = *v;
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
      if (auto v = im.attr_number<int64_t>(m, "complete", H5T_NATIVE_INT64)) {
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
  radius_ = im.read_all<double>("/particles/radius", H5T_NATIVE_DOUBLE);
  const hsize_t N = radius_.size();
  if (im.dims("/particles/radius").size() != 1) im.fail("/particles/radius must be one-dimensional");
  expect_shape("/particles/division", {N});
  division_ = im.read_all<int32_t>("/particles/division", H5T_NATIVE_INT32);
  expect_shape("/particles/initial_position", {N, 2});
  initial_position_ = im.read_all<double>("/particles/initial_position", H5T_NATIVE_DOUBLE);
  if (im.exists("/particles/mass")) {
    expect_shape("/particles/mass", {N});
    mass_ = im.read_all<double>("/particles/mass", H5T_NATIVE_DOUBLE);
  }
  if (im.exists("/particles/support")) {
    expect_shape("/particles/support", {N});
    support_ = im.read_all<int32_t>("/particles/support", H5T_NATIVE_INT32);
  } else {
    support_.assign(N, 0);
  }
  if (im.exists("/supports/name")) support_names_ = im.read_strings("/supports/name");
  for (int32_t d : division_)
    if (d < 0 || static_cast<std::size_t>(d) >= division_names_.size())
      im.fail("/particles/division holds " + std::to_string(d) + ", outside /divisions/name [" +
              std::to_string(division_names_.size()) + "]");

  bond_i_ = im.read_all<int32_t>("/bonds/i", H5T_NATIVE_INT32);
  const hsize_t M = bond_i_.size();
  expect_shape("/bonds/j", {M});
  bond_j_ = im.read_all<int32_t>("/bonds/j", H5T_NATIVE_INT32);
  expect_shape("/bonds/division", {M});
  bond_division_ = im.read_all<int32_t>("/bonds/division", H5T_NATIVE_INT32);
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
    bond_rest_length_ = im.read_all<double>("/bonds/rest_length", H5T_NATIVE_DOUBLE);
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
  frame_time_ = im.read_all<double>("/frames/time", H5T_NATIVE_DOUBLE);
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
    im.open_dataset(name);
}

RunFile::~RunFile() = default;
RunFile::RunFile(RunFile&&) noexcept = default;
RunFile& RunFile::operator=(RunFile&&) noexcept = default;

std::vector<double> RunFile::frame_position(std::size_t f) const {
  QuietHdf5 quiet;
  return impl_->read_block<double>("/frames/position", H5T_NATIVE_DOUBLE, {f, 0, 0}, {1, particle_count(), 2});
}

std::vector<uint8_t> RunFile::frame_bond_state(std::size_t f) const {
  QuietHdf5 quiet;
  return impl_->read_block<uint8_t>("/frames/bond_state", H5T_NATIVE_UINT8, {f, 0}, {1, bond_count()});
}

bool RunFile::has_frame_velocity() const {
  QuietHdf5 quiet;
  return impl_->exists("/frames/velocity");
}

std::vector<double> RunFile::frame_velocity(std::size_t f) const {
  if (!has_frame_velocity()) return {};
  QuietHdf5 quiet;
  return impl_->read_block<double>("/frames/velocity", H5T_NATIVE_DOUBLE, {f, 0, 0}, {1, particle_count(), 2});
}

bool RunFile::has_frame_bond_normal_force() const {
  QuietHdf5 quiet;
  return impl_->exists("/frames/bond_normal_force");
}

std::vector<double> RunFile::frame_bond_normal_force(std::size_t f) const {
  if (!has_frame_bond_normal_force()) return {};
  QuietHdf5 quiet;
  return impl_->read_block<double>("/frames/bond_normal_force", H5T_NATIVE_DOUBLE, {f, 0}, {1, bond_count()});
}

bool RunFile::has_frame_contacts() const {
  QuietHdf5 quiet;
  return impl_->exists("/frames/contact_offset") && impl_->exists("/frames/contact_i") &&
         impl_->exists("/frames/contact_j") && impl_->exists("/frames/contact_normal_force");
}

FrameContacts RunFile::frame_contacts(std::size_t f) const {
  FrameContacts out;
  if (!has_frame_contacts()) return out;
  QuietHdf5 quiet;
  const Impl& im = *impl_;
  std::vector<hsize_t> od = im.dims("/frames/contact_offset");
  if (od.size() != 1 || od[0] < f + 2) return out;  // frame's contacts not (yet) indexed
  std::vector<int64_t> off = im.read_block<int64_t>("/frames/contact_offset", H5T_NATIVE_INT64, {f}, {2});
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
  out.i = im.read_block<int32_t>("/frames/contact_i", H5T_NATIVE_INT32, {start}, {count});
  out.j = im.read_block<int32_t>("/frames/contact_j", H5T_NATIVE_INT32, {start}, {count});
  out.normal_force = im.read_block<double>("/frames/contact_normal_force", H5T_NATIVE_DOUBLE, {start}, {count});
  const auto N = static_cast<int32_t>(particle_count());
  for (std::size_t k = 0; k < out.i.size(); ++k)
    if (out.i[k] < 0 || out.j[k] < 0 || out.i[k] >= N || out.j[k] >= N)
      im.fail("/frames/contact_i, contact_j name a disc outside /particles");
  return out;
}

bool RunFile::has_series(const std::string& name) const {
  QuietHdf5 quiet;
  return impl_->exists("/series/time") && impl_->exists("/series/" + name);
}

const std::vector<double>& RunFile::series_time() const {
  if (!impl_->series_time) {
    QuietHdf5 quiet;
    impl_->series_time = impl_->exists("/series/time")
                             ? impl_->read_all<double>("/series/time", H5T_NATIVE_DOUBLE)
                             : std::vector<double>{};
  }
  return *impl_->series_time;
}

std::vector<double> RunFile::series(const std::string& name) const {
  const std::vector<double>& t = series_time();
  QuietHdf5 quiet;
  const std::string full = "/series/" + name;
  if (!impl_->exists("/series/time")) impl_->fail("missing dataset /series/time");
  std::vector<hsize_t> d = impl_->dims(full);
  if (d.size() != 1) impl_->fail(full + " must be one-dimensional [S]");
  std::vector<double> v = impl_->read_all<double>(full, H5T_NATIVE_DOUBLE);
  v.resize(std::min(v.size(), t.size()));
  return v;
}

std::vector<double> RunFile::series_matrix(const std::string& name, std::size_t& columns) const {
  const std::vector<double>& t = series_time();
  QuietHdf5 quiet;
  const std::string full = "/series/" + name;
  std::vector<hsize_t> d = impl_->dims(full);
  if (d.size() != 2) impl_->fail(full + " must be two-dimensional [S,D]");
  columns = static_cast<std::size_t>(d[1]);
  std::vector<double> v = impl_->read_all<double>(full, H5T_NATIVE_DOUBLE);
  v.resize(std::min<std::size_t>(v.size(), t.size() * columns));
  return v;
}

const CrackEvents& RunFile::cracks() const {
  if (!impl_->cracks) {
    QuietHdf5 quiet;
    const Impl& im = *impl_;
    CrackEvents c;
    c.time = im.read_all<double>("/cracks/time", H5T_NATIVE_DOUBLE);
    c.bond = im.read_all<int32_t>("/cracks/bond", H5T_NATIVE_INT32);
    c.cause = im.read_all<uint8_t>("/cracks/cause", H5T_NATIVE_UINT8);
    c.x = im.read_all<double>("/cracks/x", H5T_NATIVE_DOUBLE);
    c.z = im.read_all<double>("/cracks/z", H5T_NATIVE_DOUBLE);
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

}  // namespace mdem::reports
