// Thin RAII layer over the HDF5 C API: just what the run writer needs (extendible, chunked,
// compressed datasets appended row by row; attributes; string arrays).
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mdem::solver::h5 {

template <typename T> hid_t native_type();
template <> inline hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t native_type<int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t native_type<int64_t>() { return H5T_NATIVE_INT64; }
template <> inline hid_t native_type<uint8_t>() { return H5T_NATIVE_UINT8; }

class File {
 public:
  File() = default;
  explicit File(const std::string& path);  // create (truncate); throws std::runtime_error
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  hid_t id() const { return id_; }
  void flush();
  void close();

  void group(const std::string& path);
  void attr(const std::string& object, const std::string& name, const std::string& value);
  void attr(const std::string& object, const std::string& name, double value);
  void attr(const std::string& object, const std::string& name, int64_t value);

  // Fixed-size datasets written once.
  template <typename T>
  void write(const std::string& path, const std::vector<T>& data, std::vector<hsize_t> dims = {});
  void write_strings(const std::string& path, const std::vector<std::string>& data);

 private:
  hid_t id_ = -1;
};

// A dataset that grows along its first axis; `row` is the shape of one row (empty for 1-D).
class Appendable {
 public:
  Appendable() = default;
  template <typename T>
  static Appendable create(File& f, const std::string& path, std::vector<hsize_t> row, hsize_t chunk_rows,
                           bool compress);
  ~Appendable();
  Appendable(Appendable&& o) noexcept;
  Appendable& operator=(Appendable&& o) noexcept;
  Appendable(const Appendable&) = delete;
  Appendable& operator=(const Appendable&) = delete;

  // Appends `rows` rows stored contiguously at data.
  template <typename T>
  void append(const T* data, hsize_t rows);
  hsize_t rows() const { return rows_; }

 private:
  hid_t dset_ = -1, type_ = -1;
  std::vector<hsize_t> row_;
  hsize_t rows_ = 0;
};

}  // namespace mdem::solver::h5
