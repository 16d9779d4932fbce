// Minimal HDF5 reading for tests: shapes and raw bytes of datasets.
#pragma once
#include <hdf5.h>

#include <string>
#include <vector>

namespace mdem::fixtures {

struct H5Dataset {
  bool exists = false;
  std::vector<hsize_t> dims;
  std::vector<unsigned char> bytes;
};

inline H5Dataset read_dataset(const std::string& file, const std::string& path) {
  H5Dataset out;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t ds = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (ds >= 0) {
    out.exists = true;
    const hid_t sp = H5Dget_space(ds);
    out.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(sp)));
    H5Sget_simple_extent_dims(sp, out.dims.data(), nullptr);
    const hid_t type = H5Dget_type(ds);
    if (H5Tis_variable_str(type) <= 0) {
      out.bytes.resize(H5Dget_storage_size(ds) > 0 ? static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)) * H5Tget_size(type) : 0);
      if (!out.bytes.empty()) H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.bytes.data());
    }
    H5Tclose(type);
    H5Sclose(sp);
    H5Dclose(ds);
  }
  H5Fclose(f);
  return out;
}

}  // namespace mdem::fixtures

namespace mdem::fixtures {

// Every dataset docs/output.md lists, for the shape and byte-for-byte comparisons.
inline const std::vector<std::string> kContractDatasets = {
    "/divisions/name", "/supports/name", "/particles/radius", "/particles/mass", "/particles/division",
    "/particles/support", "/particles/initial_position", "/bonds/i", "/bonds/j", "/bonds/rest_length",
    "/bonds/division", "/bonds/connectivity", "/frames/time", "/frames/position", "/frames/velocity",
    "/frames/rotation", "/frames/bond_state", "/frames/bond_normal_force", "/frames/contact_offset",
    "/frames/contact_i", "/frames/contact_j", "/frames/contact_normal_force", "/series/time",
    "/series/ground_acceleration", "/series/ground_displacement", "/series/base_shear",
    "/series/top_displacement", "/series/kinetic_energy", "/series/strain_energy", "/series/cracks_tension",
    "/series/cracks_shear", "/series/platen_force", "/series/platen_displacement", "/series/lateral_strain",
    "/series/division_cracks_tension", "/series/division_cracks_shear", "/cracks/time", "/cracks/bond",
    "/cracks/cause", "/cracks/x", "/cracks/z"};

inline double read_attr_double(const std::string& file, const std::string& object, const std::string& name) {
  double v = 0.0;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  const hid_t a = H5Aopen_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
  }
  H5Fclose(f);
  return v;
}

}  // namespace mdem::fixtures
