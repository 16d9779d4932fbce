// RAII helpers over the HDF5 C API (see file.hpp).
#include "h5/file.hpp"

#include <algorithm>

namespace mdem::h5 {
namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: cannot " + what);
}
// Creation properties without object times: HDF5 stamps every object header with its creation
// and change times by default, so that two runs of one scenario differed in a hundred bytes
// (mdem sweep's serial and MPI run files must be byte-identical, docs/output.md).
hid_t untimed(hid_t property_class) {
  const hid_t p = H5Pcreate(property_class);
  if (p >= 0) H5Pset_obj_track_times(p, 0);
  return p;
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: cannot " + what);
  return id;
}

// Opens the attribute holder: "/" and groups.
hid_t open_object(hid_t file, const std::string& object) {
  return checked(H5Oopen(file, object.c_str(), H5P_DEFAULT), "open " + object);
}

void write_attr(hid_t file, const std::string& object, const std::string& name, hid_t type, const void* value) {
  const hid_t obj = open_object(file, object);
  const hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  const hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = a >= 0 ? H5Awrite(a, type, value) : -1;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Oclose(obj);
  check(st, "write attribute " + object + "@" + name);
}

// Opens an attribute if it exists; -1 otherwise.
hid_t open_attr(hid_t file, const std::string& object, const std::string& name) {
  if (file < 0 || H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return -1;
  return H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
}

template <typename T>
std::optional<T> read_number_attr(hid_t file, const std::string& object, const std::string& name, hid_t mem_type,
                                  H5T_class_t want) {
  const hid_t a = open_attr(file, object, name);
  if (a < 0) return std::nullopt;
  std::optional<T> out;
  const hid_t type = H5Aget_type(a);
  const hid_t space = H5Aget_space(a);
  T v{};
  const H5T_class_t cls = H5Tget_class(type);
  if ((cls == want || cls == H5T_INTEGER || cls == H5T_FLOAT) && H5Sget_simple_extent_npoints(space) == 1 &&
      H5Aread(a, mem_type, &v) >= 0)
    out = v;
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

hid_t utf8_string_type() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

// A memory string type for reading strings stored as `stored`: the same character set
// (HDF5 does not convert between ASCII and UTF-8), variable or of `size` bytes.
hid_t memory_string_type(hid_t stored, size_t size) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, size);
  H5Tset_cset(type, H5Tget_cset(stored));
  return type;
}

// A fixed-length string as stored: up to its first NUL, trailing spaces dropped (space padding).
std::string fixed_string(const char* p, size_t size) {
  std::string s(p, size);
  s.erase(std::min(s.find('\0'), s.size()));
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

void init() {
  static const bool once = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

bool is_hdf5(const std::string& path) {
  init();
  return H5Fis_hdf5(path.c_str()) > 0;
}

File::File(const std::string& path, Mode mode) { open(path, mode); }

File::~File() {
  if (id_ >= 0) H5Fclose(id_);  // errors here cannot be reported; close() reports them
}

void File::open(const std::string& path, Mode mode) {
  if (id_ >= 0) close();
  init();
  path_ = path;
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  // 1.10 as the upper bound too: the files stay readable by HDF5 1.10 whatever library writes them.
  if (mode == Mode::create_swmr) H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110);
  if (mode == Mode::write_unlocked) H5Pset_file_locking(fapl, false, true);
  if (mode == Mode::create || mode == Mode::create_swmr) {
    // The root group is made with the file: in the 1.10 format its header would keep times too.
    const hid_t fcpl = untimed(H5P_FILE_CREATE);
    id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fcpl);
    H5Pclose(fapl);
    if (id_ < 0) throw Error("cannot create " + path + " (is the folder writable, or the file open in another program?)");
  } else {
    id_ = H5Fopen(path.c_str(), mode == Mode::read ? H5F_ACC_RDONLY : H5F_ACC_RDWR, fapl);
    H5Pclose(fapl);
    if (id_ < 0) throw Error("cannot open " + path + " as HDF5 (damaged, truncated or in use?)");
  }
}

bool File::start_swmr_write() {
  H5F_info2_t info{};
  check(H5Fget_info2(id_, &info), "read the format of " + path_);
  if (info.super.version < 3) return false;  // SWMR needs superblock 3 (create_swmr)
  check(H5Fstart_swmr_write(id_), "start SWMR writing " + path_);
  return true;
}

void File::close() {
  if (id_ < 0) return;
  const herr_t st = H5Fclose(id_);
  id_ = -1;
  check(st, "close " + path_ + " (disk full or I/O error?)");
}

void File::flush() {
  if (id_ >= 0) check(H5Fflush(id_, H5F_SCOPE_GLOBAL), "flush " + path_ + " (disk full or I/O error?)");
}

void File::group(const std::string& path) {
  if (H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0) return;
  const hid_t gcpl = untimed(H5P_GROUP_CREATE);
  const hid_t g = H5Gcreate2(id_, path.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  checked(g, "create " + path);
  H5Gclose(g);
}

void File::attr(const std::string& object, const std::string& name, const std::string& value) {
  const hid_t type = utf8_string_type();
  const char* p = value.c_str();
  try {
    write_attr(id_, object, name, type, &p);
  } catch (...) {
    H5Tclose(type);
    throw;
  }
  H5Tclose(type);
}

void File::attr(const std::string& object, const std::string& name, double value) {
  write_attr(id_, object, name, H5T_NATIVE_DOUBLE, &value);
}

void File::attr(const std::string& object, const std::string& name, int64_t value) {
  write_attr(id_, object, name, H5T_NATIVE_INT64, &value);
}

std::optional<std::string> File::attr_string(const std::string& object, const std::string& name) const {
  const hid_t a = open_attr(id_, object, name);
  if (a < 0) return std::nullopt;
  std::optional<std::string> out;
  const hid_t type = H5Aget_type(a);
  if (H5Tget_class(type) == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      const hid_t mem = memory_string_type(type, H5T_VARIABLE);
      char* p = nullptr;
      if (H5Aread(a, mem, &p) >= 0) {
        out = std::string(p ? p : "");
        if (p) H5free_memory(p);
      }
      H5Tclose(mem);
    } else {
      const size_t size = H5Tget_size(type);
      const hid_t mem = memory_string_type(type, size);
      std::string s(size, '\0');
      if (H5Aread(a, mem, s.data()) >= 0) out = fixed_string(s.data(), size);
      H5Tclose(mem);
    }
  }
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

std::optional<double> File::attr_double(const std::string& object, const std::string& name) const {
  return read_number_attr<double>(id_, object, name, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}

std::optional<int64_t> File::attr_int(const std::string& object, const std::string& name) const {
  return read_number_attr<int64_t>(id_, object, name, H5T_NATIVE_INT64, H5T_INTEGER);
}

bool File::exists(const std::string& path) const {
  if (id_ < 0 || path.empty() || path[0] != '/') return false;
  for (std::size_t p = path.find('/', 1);; p = path.find('/', p + 1)) {
    const std::string part = path.substr(0, p);
    if (H5Lexists(id_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (p == std::string::npos) return true;
  }
}

std::vector<std::string> File::members(const std::string& group) const {
  std::vector<std::string> out;
  if (!exists(group)) return out;
  const hid_t g = checked(H5Gopen2(id_, group.c_str(), H5P_DEFAULT), "open group " + group);
  H5G_info_t info{};
  herr_t st = H5Gget_info(g, &info);
  for (hsize_t k = 0; st >= 0 && k < info.nlinks; ++k) {
    const ssize_t n = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (n < 0) {
      st = -1;
      break;
    }
    std::string name(static_cast<std::size_t>(n) + 1, '\0');
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(n));
    out.push_back(std::move(name));
  }
  H5Gclose(g);
  check(st, "list " + group);
  return out;
}

void File::remove(const std::string& path) {
  if (!exists(path)) return;
  check(H5Ldelete(id_, path.c_str(), H5P_DEFAULT), "remove " + path);
}

void File::write_row_view(const std::string& path, const std::string& source, hsize_t row) {
  const hid_t src = checked(H5Dopen2(id_, source.c_str(), H5P_DEFAULT), "open " + source);
  const hid_t src_space = H5Dget_space(src);
  const hid_t type = H5Dget_type(src);
  const int rank = H5Sget_simple_extent_ndims(src_space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 1)), 0);
  H5Sget_simple_extent_dims(src_space, dims.data(), nullptr);
  hid_t view_space = -1, dcpl = -1, lcpl = -1, ds = -1;
  herr_t st = rank >= 2 && row < dims[0] ? 0 : -1;
  if (st >= 0) {
    std::vector<hsize_t> start(dims.size(), 0), count(dims);
    start[0] = row;
    count[0] = 1;
    st = H5Sselect_hyperslab(src_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    view_space = H5Screate_simple(rank - 1, dims.data() + 1, nullptr);
    dcpl = untimed(H5P_DATASET_CREATE);
    lcpl = H5Pcreate(H5P_LINK_CREATE);
    // "." is this file, whatever its name becomes (NAME.partial is renamed to NAME).
    if (st >= 0) st = H5Pset_virtual(dcpl, view_space, ".", source.c_str(), src_space);
    if (st >= 0) st = H5Pset_create_intermediate_group(lcpl, 1);
    if (st >= 0) ds = H5Dcreate2(id_, path.c_str(), type, view_space, lcpl, dcpl, H5P_DEFAULT);
    if (ds < 0) st = -1;
  }
  if (ds >= 0) H5Dclose(ds);
  if (lcpl >= 0) H5Pclose(lcpl);
  if (dcpl >= 0) H5Pclose(dcpl);
  if (view_space >= 0) H5Sclose(view_space);
  H5Tclose(type);
  H5Sclose(src_space);
  H5Dclose(src);
  check(st, "create " + path + " as row " + std::to_string(row) + " of " + source);
}

std::vector<hsize_t> File::dims(const std::string& path) const {
  if (!exists(path)) throw Error("HDF5: missing dataset " + path);
  const hid_t ds = checked(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), "open " + path);
  const hid_t sp = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(sp, d.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(ds);
  if (rank < 0) throw Error("HDF5: cannot read the shape of " + path);
  return d;
}

template <typename T>
void File::write(const std::string& path, const std::vector<T>& data, std::vector<hsize_t> dims, bool compress) {
  if (dims.empty()) dims = {static_cast<hsize_t>(data.size())};
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t dcpl = untimed(H5P_DATASET_CREATE);
  if (compress && data.size() > 4096) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::min<hsize_t>(dims[0], 65536);
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(dcpl, 4);
  }
  const hid_t ds = H5Dcreate2(id_, path.c_str(), native_type<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  herr_t st = ds >= 0 ? 0 : -1;
  if (ds >= 0 && !data.empty()) st = H5Dwrite(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (ds >= 0 && H5Dclose(ds) < 0) st = -1;
  H5Pclose(dcpl);
  H5Sclose(space);
  check(st, "write " + path + " (disk full?)");
}

template <typename T>
std::vector<T> File::read(const std::string& path) const {
  if (!exists(path)) throw Error("HDF5: missing dataset " + path);
  const hid_t ds = checked(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), "open " + path);
  const hid_t sp = H5Dget_space(ds);
  const hssize_t n = H5Sget_simple_extent_npoints(sp);
  std::vector<T> out(n > 0 ? static_cast<std::size_t>(n) : 0);
  herr_t st = n >= 0 ? 0 : -1;
  if (n > 0) st = H5Dread(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(sp);
  H5Dclose(ds);
  check(st, "read " + path + " as a number array");
  return out;
}

template <typename T>
std::vector<T> File::read_block(const std::string& path, const std::vector<hsize_t>& start,
                                const std::vector<hsize_t>& count) const {
  if (!exists(path)) throw Error("HDF5: missing dataset " + path);
  hsize_t n = 1;
  for (hsize_t c : count) n *= c;
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n == 0) return out;
  const hid_t ds = checked(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), "open " + path);
  const hid_t fspace = H5Dget_space(ds);
  herr_t st = static_cast<int>(count.size()) == H5Sget_simple_extent_ndims(fspace) && start.size() == count.size()
                  ? H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr)
                  : -1;
  if (st >= 0 && H5Sselect_valid(fspace) <= 0) st = -1;
  if (st >= 0) {
    const hid_t mspace = H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr);
    st = H5Dread(ds, native_type<T>(), mspace, fspace, H5P_DEFAULT, out.data());
    H5Sclose(mspace);
  }
  H5Sclose(fspace);
  H5Dclose(ds);
  check(st, "read a block of " + path);
  return out;
}

std::vector<unsigned char> File::read_raw(const std::string& path) const {
  if (!exists(path)) throw Error("HDF5: missing dataset " + path);
  const hid_t ds = checked(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), "open " + path);
  const hid_t type = H5Dget_type(ds);
  const hid_t sp = H5Dget_space(ds);
  std::vector<unsigned char> out;
  herr_t st = 0;
  const hssize_t n = H5Sget_simple_extent_npoints(sp);
  if (H5Tis_variable_str(type) <= 0 && n > 0) {
    out.resize(static_cast<std::size_t>(n) * H5Tget_size(type));
    st = H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  }
  H5Sclose(sp);
  H5Tclose(type);
  H5Dclose(ds);
  check(st, "read " + path);
  return out;
}

#define MDEM_H5_INSTANTIATE(T)                                                                          \
  template void File::write<T>(const std::string&, const std::vector<T>&, std::vector<hsize_t>, bool); \
  template std::vector<T> File::read<T>(const std::string&) const;                                     \
  template std::vector<T> File::read_block<T>(const std::string&, const std::vector<hsize_t>&,         \
                                              const std::vector<hsize_t>&) const;
MDEM_H5_INSTANTIATE(double)
MDEM_H5_INSTANTIATE(float)
MDEM_H5_INSTANTIATE(int32_t)
MDEM_H5_INSTANTIATE(int64_t)
MDEM_H5_INSTANTIATE(uint8_t)
MDEM_H5_INSTANTIATE(uint16_t)
#undef MDEM_H5_INSTANTIATE

void File::write_strings(const std::string& path, const std::vector<std::string>& data) {
  const hid_t type = utf8_string_type();
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  const hsize_t n = data.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t dcpl = untimed(H5P_DATASET_CREATE);
  const hid_t ds = H5Dcreate2(id_, path.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  herr_t st = ds >= 0 ? 0 : -1;
  if (ds >= 0 && n > 0) st = H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
  if (ds >= 0 && H5Dclose(ds) < 0) st = -1;
  H5Sclose(space);
  H5Tclose(type);
  check(st, "write " + path + " (disk full?)");
}

std::vector<std::string> File::read_strings(const std::string& path) const {
  if (!exists(path)) throw Error("HDF5: missing dataset " + path);
  const hid_t ds = checked(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), "open " + path);
  const hid_t ftype = H5Dget_type(ds);
  const hid_t sp = H5Dget_space(ds);
  const hssize_t n = H5Sget_simple_extent_npoints(sp);
  std::vector<std::string> out;
  herr_t st = n >= 0 && H5Tget_class(ftype) == H5T_STRING ? 0 : -1;
  if (st >= 0 && n > 0 && H5Tis_variable_str(ftype) > 0) {
    const hid_t mem = memory_string_type(ftype, H5T_VARIABLE);
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    st = H5Dread(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
    if (st >= 0)
      for (char* p : ptrs) out.emplace_back(p ? p : "");
    if (st >= 0) H5Dvlen_reclaim(mem, sp, H5P_DEFAULT, ptrs.data());
    H5Tclose(mem);
  } else if (st >= 0 && n > 0) {
    const size_t size = H5Tget_size(ftype);
    const hid_t mem = memory_string_type(ftype, size);
    std::vector<char> buf(static_cast<std::size_t>(n) * size, '\0');
    st = H5Dread(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    if (st >= 0)
      for (hssize_t k = 0; k < n; ++k) out.push_back(fixed_string(buf.data() + std::size_t(k) * size, size));
    H5Tclose(mem);
  }
  H5Sclose(sp);
  H5Tclose(ftype);
  H5Dclose(ds);
  check(st, "read strings " + path);
  return out;
}

template <typename T>
Appendable Appendable::create(File& f, const std::string& path, std::vector<hsize_t> row, hsize_t chunk_rows,
                              bool compress) {
  Appendable a;
  a.row_ = row;
  a.path_ = path;
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{std::max<hsize_t>(chunk_rows, 1)};
  for (hsize_t r : row) {
    dims.push_back(r);
    maxdims.push_back(r);
    chunk.push_back(std::max<hsize_t>(r, 1));
  }
  // Keep chunks under ~1 MiB so that a frame of a 10⁶-disc model is split, not one giant chunk.
  hsize_t bytes = sizeof(T);
  for (hsize_t c : chunk) bytes *= c;
  for (std::size_t k = 1; k < chunk.size() && bytes > (1u << 20); ++k) {
    while (chunk[k] > 1 && bytes > (1u << 20)) {
      chunk[k] = (chunk[k] + 1) / 2;
      bytes = sizeof(T);
      for (hsize_t c : chunk) bytes *= c;
    }
  }
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data());
  const hid_t dcpl = untimed(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 3);
  }
  a.dset_ = H5Dcreate2(f.id(), path.c_str(), native_type<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(space);
  checked(a.dset_, "create " + path);
  return a;
}

template Appendable Appendable::create<double>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);
template Appendable Appendable::create<int32_t>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);
template Appendable Appendable::create<int64_t>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);
template Appendable Appendable::create<uint8_t>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);

Appendable Appendable::open(File& f, const std::string& path) {
  Appendable a;
  a.path_ = path;
  if (!f.exists(path)) throw Error("HDF5: missing dataset " + path);
  a.dset_ = checked(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT), "open " + path);
  const hid_t sp = H5Dget_space(a.dset_);
  const int rank = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0))), maxdims(dims.size());
  if (rank > 0) H5Sget_simple_extent_dims(sp, dims.data(), maxdims.data());
  H5Sclose(sp);
  if (rank < 1 || maxdims[0] != H5S_UNLIMITED) throw Error("HDF5: " + path + " is not extendible");
  a.rows_ = dims[0];
  a.row_.assign(dims.begin() + 1, dims.end());
  return a;
}

Appendable::~Appendable() {
  if (dset_ >= 0) H5Dclose(dset_);
}

Appendable::Appendable(Appendable&& o) noexcept
    : dset_(o.dset_), path_(std::move(o.path_)), row_(std::move(o.row_)), rows_(o.rows_) {
  o.dset_ = -1;
}

Appendable& Appendable::operator=(Appendable&& o) noexcept {
  if (this != &o) {
    if (dset_ >= 0) H5Dclose(dset_);
    dset_ = o.dset_; path_ = std::move(o.path_); row_ = std::move(o.row_); rows_ = o.rows_;
    o.dset_ = -1;
  }
  return *this;
}

void Appendable::close() {
  if (dset_ < 0) return;
  const herr_t st = H5Dclose(dset_);
  dset_ = -1;
  check(st, "write " + path_ + " (disk full?)");
}

template <typename T>
void Appendable::append(const T* data, hsize_t rows) {
  if (rows == 0) return;
  std::vector<hsize_t> dims{rows_ + rows}, start{rows_}, count{rows};
  for (hsize_t r : row_) {
    dims.push_back(r);
    start.push_back(0);
    count.push_back(r);
  }
  check(H5Dset_extent(dset_, dims.data()), "extend " + path_);
  const hid_t fspace = H5Dget_space(dset_);
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const hid_t mspace = H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr);
  const herr_t st = H5Dwrite(dset_, native_type<T>(), mspace, fspace, H5P_DEFAULT, data);
  H5Sclose(mspace);
  H5Sclose(fspace);
  check(st, "append to " + path_ + " (disk full?)");
  rows_ += rows;
}

template void Appendable::append<double>(const double*, hsize_t);
template void Appendable::append<int32_t>(const int32_t*, hsize_t);
template void Appendable::append<int64_t>(const int64_t*, hsize_t);
template void Appendable::append<uint8_t>(const uint8_t*, hsize_t);

void Appendable::truncate(hsize_t rows) {
  if (rows > rows_) throw Error("HDF5: " + path_ + " has fewer rows than the checkpoint says");
  std::vector<hsize_t> dims{rows};
  dims.insert(dims.end(), row_.begin(), row_.end());
  check(H5Dset_extent(dset_, dims.data()), "cut back " + path_);
  rows_ = rows;
}

std::string library_version() {
  unsigned major = 0, minor = 0, release = 0;
  H5get_libversion(&major, &minor, &release);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
}

void skip_library_teardown_at_exit() { H5dont_atexit(); }

}  // namespace mdem::h5
