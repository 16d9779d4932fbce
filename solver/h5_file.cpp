// RAII helpers over the HDF5 C API (see h5_file.hpp).
#include "solver/h5_file.hpp"

#include <stdexcept>

namespace mdem::solver::h5 {
namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

// Opens (or creates) the attribute holder: "/" and groups.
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

}  // namespace

File::File(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us, once
  id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id_ < 0) throw std::runtime_error("cannot create " + path + " (is the folder writable?)");
}

File::~File() { close(); }

void File::close() {
  if (id_ >= 0) {
    H5Fclose(id_);
    id_ = -1;
  }
}

void File::flush() {
  if (id_ >= 0) H5Fflush(id_, H5F_SCOPE_GLOBAL);
}

void File::group(const std::string& path) {
  if (H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0) return;
  const hid_t g = checked(H5Gcreate2(id_, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + path);
  H5Gclose(g);
}

void File::attr(const std::string& object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const char* p = value.c_str();
  write_attr(id_, object, name, type, &p);
  H5Tclose(type);
}

void File::attr(const std::string& object, const std::string& name, double value) {
  write_attr(id_, object, name, H5T_NATIVE_DOUBLE, &value);
}

void File::attr(const std::string& object, const std::string& name, int64_t value) {
  write_attr(id_, object, name, H5T_NATIVE_INT64, &value);
}

template <typename T>
void File::write(const std::string& path, const std::vector<T>& data, std::vector<hsize_t> dims) {
  if (dims.empty()) dims = {static_cast<hsize_t>(data.size())};
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (data.size() > 4096) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::min<hsize_t>(dims[0], 65536);
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(dcpl, 4);
  }
  const hid_t ds = H5Dcreate2(id_, path.c_str(), native_type<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  herr_t st = ds >= 0 ? 0 : -1;
  if (ds >= 0 && !data.empty()) st = H5Dwrite(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (ds >= 0) H5Dclose(ds);
  H5Pclose(dcpl);
  H5Sclose(space);
  check(st, "write " + path);
}

template void File::write<double>(const std::string&, const std::vector<double>&, std::vector<hsize_t>);
template void File::write<int32_t>(const std::string&, const std::vector<int32_t>&, std::vector<hsize_t>);
template void File::write<int64_t>(const std::string&, const std::vector<int64_t>&, std::vector<hsize_t>);
template void File::write<uint8_t>(const std::string&, const std::vector<uint8_t>&, std::vector<hsize_t>);

void File::write_strings(const std::string& path, const std::vector<std::string>& data) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  const hsize_t n = data.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t ds = H5Dcreate2(id_, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = ds >= 0 ? 0 : -1;
  if (ds >= 0 && n > 0) st = H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  H5Tclose(type);
  check(st, "write " + path);
}

template <typename T>
Appendable Appendable::create(File& f, const std::string& path, std::vector<hsize_t> row, hsize_t chunk_rows,
                              bool compress) {
  Appendable a;
  a.row_ = row;
  a.type_ = native_type<T>();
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
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 3);
  }
  a.dset_ = H5Dcreate2(f.id(), path.c_str(), a.type_, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(space);
  checked(a.dset_, "create " + path);
  return a;
}

template Appendable Appendable::create<double>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);
template Appendable Appendable::create<int32_t>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);
template Appendable Appendable::create<int64_t>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);
template Appendable Appendable::create<uint8_t>(File&, const std::string&, std::vector<hsize_t>, hsize_t, bool);

Appendable::~Appendable() {
  if (dset_ >= 0) H5Dclose(dset_);
}

Appendable::Appendable(Appendable&& o) noexcept : dset_(o.dset_), type_(o.type_), row_(std::move(o.row_)), rows_(o.rows_) {
  o.dset_ = -1;
}

Appendable& Appendable::operator=(Appendable&& o) noexcept {
  if (this != &o) {
    if (dset_ >= 0) H5Dclose(dset_);
    dset_ = o.dset_; type_ = o.type_; row_ = std::move(o.row_); rows_ = o.rows_;
    o.dset_ = -1;
  }
  return *this;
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
  check(H5Dset_extent(dset_, dims.data()), "extend dataset");
  const hid_t fspace = H5Dget_space(dset_);
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const hid_t mspace = H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr);
  const herr_t st = H5Dwrite(dset_, native_type<T>(), mspace, fspace, H5P_DEFAULT, data);
  H5Sclose(mspace);
  H5Sclose(fspace);
  check(st, "append to dataset (disk full?)");
  rows_ += rows;
}

template void Appendable::append<double>(const double*, hsize_t);
template void Appendable::append<int32_t>(const int32_t*, hsize_t);
template void Appendable::append<int64_t>(const int64_t*, hsize_t);
template void Appendable::append<uint8_t>(const uint8_t*, hsize_t);

}  // namespace mdem::solver::h5
