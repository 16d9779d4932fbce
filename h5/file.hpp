// The one HDF5 layer (library mdem_h5): a thin RAII wrapper over the HDF5 C API for the run
// writer and checkpoints (extendible, chunked, compressed datasets appended row by row and
// cut back on resume), the calibration curves, reports' RunFile (whole and block reads,
// attributes read leniently) and the tests' own small files. Every failure is an h5::Error
// naming the object; callers that face a user (reports) put the file name in front.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mdem::h5 {

// "cannot read /frames/position", "missing dataset /cracks/x": what failed, on which object.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

template <typename T> hid_t native_type();
template <> inline hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> inline hid_t native_type<int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t native_type<int64_t>() { return H5T_NATIVE_INT64; }
template <> inline hid_t native_type<uint8_t>() { return H5T_NATIVE_UINT8; }
template <> inline hid_t native_type<uint16_t>() { return H5T_NATIVE_UINT16; }

// Call before any other HDF5 function: switches off HDF5's own error printing (we report errors
// once, ourselves) and its clean-up at exit, which crashes on a file whose close failed (disk
// full); our files are always closed, or deliberately abandoned, before exit.
void init();

// True when path is a readable HDF5 file (signature check only; nothing is opened for long).
bool is_hdf5(const std::string& path);

// "1.10.8": the HDF5 library this build runs on (mdem --version).
std::string library_version();

// Tells HDF5 not to close what is still open when the process exits (H5dont_atexit). A file
// whose flush failed (disk full inside a checkpoint copy's close) stays half-open in the library,
// and HDF5 1.10's own clean-up at exit then crashes on it (SIGSEGV in H5F__close_cb) after the
// run has already reported the failure and chosen its exit status. mdem closes every file it
// finishes; what is left open at exit is a file it gave up on. Call before any other HDF5 call.
void skip_library_teardown_at_exit();

class File {
 public:
  // create truncates; write opens an existing file.
  // create_swmr: a new file in the HDF5 1.10 format (superblock 3 and the chunk indexes that
  //   single-writer/multiple-reader access needs, start_swmr_write()); HDF5 1.8 cannot read it.
  // write_unlocked: write, without HDF5's file lock. A reader following a file in SWMR mode (h5py
  //   swmr=True) holds a shared lock on it, which would refuse the writer reopening the file after
  //   it closed it (run.h5 after a checkpoint); in the 1.10 format the superblock's write flags
  //   still keep out other writers and readers that do not read in SWMR mode.
  enum class Mode { create, create_swmr, read, write, write_unlocked };
  File() = default;
  explicit File(const std::string& path, Mode mode = Mode::create);  // throws Error
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  hid_t id() const { return id_; }
  bool is_open() const { return id_ >= 0; }
  const std::string& path() const { return path_; }
  void open(const std::string& path, Mode mode);
  // Both throw when HDF5 cannot write its buffers (disk full, I/O error).
  void flush();
  void close();
  // Single writer, multiple readers (SWMR): from now until close() readers that open the file with
  // H5F_ACC_SWMR_READ (h5py: swmr=True) see what each flush() wrote, while this file only appends to
  // its existing datasets: no new object or attribute, no attribute written, until close().
  // False, and nothing changes, when the file's format cannot (a file not made by create_swmr).
  bool start_swmr_write();

  void group(const std::string& path);
  void attr(const std::string& object, const std::string& name, const std::string& value);
  void attr(const std::string& object, const std::string& name, double value);
  void attr(const std::string& object, const std::string& name, int64_t value);
  // Absent (or of another kind) → nullopt.
  std::optional<std::string> attr_string(const std::string& object, const std::string& name) const;
  std::optional<double> attr_double(const std::string& object, const std::string& name) const;
  std::optional<int64_t> attr_int(const std::string& object, const std::string& name) const;

  // Names of the links in a group, in name order; empty when the group is absent.
  std::vector<std::string> members(const std::string& group) const;
  // True when every component of the path exists ("/a/b" checks "/a", then "/a/b").
  bool exists(const std::string& path) const;
  // Unlinks an object (its space is not reclaimed inside the file).
  void remove(const std::string& path);
  std::vector<hsize_t> dims(const std::string& path) const;

  // Fixed-size datasets written once; large ones are chunked and, if compress, deflated.
  template <typename T>
  void write(const std::string& path, const std::vector<T>& data, std::vector<hsize_t> dims = {},
             bool compress = true);
  void write_strings(const std::string& path, const std::vector<std::string>& data);
  // Whole dataset, converted to T; throws when missing or unreadable.
  template <typename T>
  std::vector<T> read(const std::string& path) const;
  // The block start..start+count (one entry per axis) of a dataset, converted to T.
  template <typename T>
  std::vector<T> read_block(const std::string& path, const std::vector<hsize_t>& start,
                            const std::vector<hsize_t>& count) const;
  // A virtual dataset at `path` (groups created as needed) that shows row `row` of the dataset
  // `source` of this file along its first axis: shape = source's without that axis, no data copied.
  // For readers that cannot select part of a dataset themselves (XDMF's per-frame grids).
  void write_row_view(const std::string& path, const std::string& source, hsize_t row);
  // Variable- or fixed-length strings (fixed ones lose their trailing NULs and spaces).
  std::vector<std::string> read_strings(const std::string& path) const;
  // The stored bytes of a fixed-size dataset in its own type, for byte-for-byte comparisons;
  // empty for variable-length strings.
  std::vector<unsigned char> read_raw(const std::string& path) const;

 private:
  hid_t id_ = -1;
  std::string path_;
};

// A dataset that grows along its first axis; `row` is the shape of one row (empty for 1-D).
class Appendable {
 public:
  Appendable() = default;
  template <typename T>
  static Appendable create(File& f, const std::string& path, std::vector<hsize_t> row, hsize_t chunk_rows,
                           bool compress);
  // An existing extendible dataset, positioned after its last row.
  static Appendable open(File& f, const std::string& path);
  ~Appendable();
  Appendable(Appendable&& o) noexcept;
  Appendable& operator=(Appendable&& o) noexcept;
  Appendable(const Appendable&) = delete;
  Appendable& operator=(const Appendable&) = delete;

  // Appends `rows` rows stored contiguously at data.
  template <typename T>
  void append(const T* data, hsize_t rows);
  // Cuts the dataset back to its first `rows` rows (resume after a checkpoint).
  void truncate(hsize_t rows);
  // Closes the dataset; throws when its buffered chunks cannot be written.
  void close();
  hsize_t rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  hid_t dset_ = -1;
  std::string path_;
  std::vector<hsize_t> row_;
  hsize_t rows_ = 0;
};

}  // namespace mdem::h5
