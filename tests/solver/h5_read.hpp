// Minimal HDF5 reading for tests, through h5/file.hpp: shapes and raw bytes of datasets.
#pragma once
#include <string>
#include <vector>

#include "h5/file.hpp"

namespace mdem::fixtures {

struct H5Dataset {
  bool exists = false;
  std::vector<hsize_t> dims;
  std::vector<unsigned char> bytes;  // as stored; empty for variable-length strings
};

// Nothing (exists = false) when the file or the dataset cannot be opened.
inline H5Dataset read_dataset(const std::string& file, const std::string& path) {
  H5Dataset out;
  try {
    const h5::File f(file, h5::File::Mode::read);
    if (!f.exists(path)) return out;
    out.dims = f.dims(path);
    out.bytes = f.read_raw(path);
    out.exists = true;
  } catch (const h5::Error&) {
    return H5Dataset{};
  }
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
    "/series/top_displacement", "/series/kinetic_energy", "/series/strain_energy", "/series/fracture_work", "/series/crushing_work", "/series/cracks_tension",
    "/series/cracks_shear", "/series/platen_force", "/series/platen_displacement", "/series/lateral_strain",
    "/series/division_cracks_tension", "/series/division_cracks_shear", "/cracks/time", "/cracks/bond",
    "/cracks/cause", "/cracks/x", "/cracks/z"};

// 0 when the file or the attribute is missing.
inline double read_attr_double(const std::string& file, const std::string& object, const std::string& name) {
  try {
    const h5::File f(file, h5::File::Mode::read);
    return f.attr_double(object, name).value_or(0.0);
  } catch (const h5::Error&) {
    return 0.0;
  }
}

}  // namespace mdem::fixtures
