// Writes small run.h5 files for the reports tests with the HDF5 C API, following
// docs/output.md, so that reports/ is tested without the solver.
#pragma once
#include <hdf5.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace mdem::reports::test {

// An empty folder of the test's own under the system's temporary folder.
inline std::filesystem::path temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("mdem_reports_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

struct RunData {
  std::map<std::string, std::string> meta_strings{{"version", "0.1.0"},
                                                  {"scenario", "name: test\nstructure:\n  template: wall\nmaterials:\n  concrete: c30.material.yaml\nload:\n  ground_motion: {kind: sine}\nduration: 1 s\n"},
                                                  {"scenario_name", "test run"},
                                                  {"dt_criterion", "spring-mass"},
                                                  {"created", "2024-01-01T00:00:00Z"},
                                                  {"status", "finished"}};
  std::map<std::string, double> meta_doubles{{"dt", 1e-5}, {"thickness", 0.2}, {"end_time", 1.0},
                                             {"step_loop_seconds", 2.5}, {"mean_interactions", 10.0}};
  std::map<std::string, int64_t> meta_ints{{"seed", 7}, {"steps", 100000}, {"threads", 2}, {"complete", 1}};

  std::vector<std::string> divisions, supports;
  std::vector<double> radius, mass, initial_position;  // position [2N]
  std::vector<int32_t> division, support;
  std::vector<int32_t> bond_i, bond_j, bond_division;
  std::vector<double> rest_length;

  std::vector<double> frame_time;
  std::vector<std::vector<double>> position, velocity;  // per frame [2N]
  std::vector<std::vector<uint8_t>> bond_state;         // per frame [M]
  std::vector<std::vector<double>> bond_force;          // per frame [M]
  std::vector<int64_t> contact_offset;                  // [F+1]
  std::vector<int32_t> contact_i, contact_j;
  std::vector<double> contact_force;

  std::vector<double> series_time;
  std::map<std::string, std::vector<double>> series;
  std::map<std::string, std::vector<int64_t>> int_series;

  std::vector<double> crack_time, crack_x, crack_z;
  std::vector<int32_t> crack_bond;
  std::vector<uint8_t> crack_cause;

  std::set<std::string> omit;  // dataset paths not to write, e.g. "/frames/bond_state"
};

namespace detail {

inline void check(herr_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("test writer: " + what);
}

inline hid_t group(hid_t file, const char* name) {
  if (H5Lexists(file, name, H5P_DEFAULT) > 0) return H5Gopen2(file, name, H5P_DEFAULT);
  return H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
}

template <class T>
void dataset(hid_t file, const RunData& r, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
             const T* data, bool chunk_first = false) {
  if (r.omit.count(name)) return;
  const std::string grp = name.substr(0, name.find('/', 1));
  hid_t g = group(file, grp.c_str());
  H5Gclose(g);
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (chunk_first && total > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = 1;
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(dcpl, 4);
  }
  hid_t d = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("test writer: cannot create " + name);
  if (total > 0) check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
}

inline void strings(hid_t file, const RunData& r, const std::string& name, const std::vector<std::string>& v) {
  if (r.omit.count(name)) return;
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  std::vector<const char*> p;
  for (const std::string& s : v) p.push_back(s.c_str());
  dataset(file, r, name, type, {v.size()}, p.data());
  H5Tclose(type);
}

inline void attr_string(hid_t obj, const std::string& name, const std::string& v) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* p = v.c_str();
  check(H5Awrite(a, type, &p), "attr " + name);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

template <class T>
void attr_number(hid_t obj, const std::string& name, hid_t type, T v) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(a, type, &v), "attr " + name);
  H5Aclose(a);
  H5Sclose(space);
}

template <class T>
std::vector<T> flatten(const std::vector<std::vector<T>>& rows) {
  std::vector<T> out;
  for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

}  // namespace detail

inline void write_run(const std::string& path, const RunData& r) {
  using namespace detail;
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("test writer: cannot create " + path);
  if (!r.omit.count("/meta")) {
    hid_t m = group(f, "/meta");
    for (const auto& [k, v] : r.meta_strings) attr_string(m, k, v);
    for (const auto& [k, v] : r.meta_doubles) attr_number(m, k, H5T_NATIVE_DOUBLE, v);
    for (const auto& [k, v] : r.meta_ints) attr_number(m, k, k == "complete" ? H5T_NATIVE_INT : H5T_NATIVE_INT64,
                                                       k == "complete" ? static_cast<int>(v) : v);
    H5Gclose(m);
  }
  const hsize_t N = r.radius.size(), M = r.bond_i.size(), F = r.frame_time.size();
  strings(f, r, "/divisions/name", r.divisions);
  if (!r.supports.empty()) strings(f, r, "/supports/name", r.supports);
  dataset(f, r, "/particles/radius", H5T_NATIVE_DOUBLE, {r.radius.size()}, r.radius.data());
  dataset(f, r, "/particles/mass", H5T_NATIVE_DOUBLE, {r.mass.size()}, r.mass.data());
  dataset(f, r, "/particles/division", H5T_NATIVE_INT32, {r.division.size()}, r.division.data());
  dataset(f, r, "/particles/support", H5T_NATIVE_INT32, {r.support.size()}, r.support.data());
  dataset(f, r, "/particles/initial_position", H5T_NATIVE_DOUBLE, {r.initial_position.size() / 2, 2}, r.initial_position.data());
  dataset(f, r, "/bonds/i", H5T_NATIVE_INT32, {r.bond_i.size()}, r.bond_i.data());
  dataset(f, r, "/bonds/j", H5T_NATIVE_INT32, {r.bond_j.size()}, r.bond_j.data());
  dataset(f, r, "/bonds/rest_length", H5T_NATIVE_DOUBLE, {r.rest_length.size()}, r.rest_length.data());
  dataset(f, r, "/bonds/division", H5T_NATIVE_INT32, {r.bond_division.size()}, r.bond_division.data());
  std::vector<int32_t> conn;
  for (std::size_t b = 0; b < M; ++b) conn.insert(conn.end(), {r.bond_i[b], r.bond_j[b]});
  dataset(f, r, "/bonds/connectivity", H5T_NATIVE_INT32, {M, 2}, conn.data());

  dataset(f, r, "/frames/time", H5T_NATIVE_DOUBLE, {r.frame_time.size()}, r.frame_time.data());
  const auto pos = flatten(r.position), vel = flatten(r.velocity), bf = flatten(r.bond_force);
  const auto bs = flatten(r.bond_state);
  dataset(f, r, "/frames/position", H5T_NATIVE_DOUBLE, {r.position.size(), N, 2}, pos.data(), true);
  if (!r.velocity.empty()) dataset(f, r, "/frames/velocity", H5T_NATIVE_DOUBLE, {r.velocity.size(), N, 2}, vel.data(), true);
  std::vector<double> rot(F * N, 0.0);
  dataset(f, r, "/frames/rotation", H5T_NATIVE_DOUBLE, {F, N}, rot.data(), true);
  dataset(f, r, "/frames/bond_state", H5T_NATIVE_UINT8, {r.bond_state.size(), M}, bs.data(), true);
  if (!r.bond_force.empty())
    dataset(f, r, "/frames/bond_normal_force", H5T_NATIVE_DOUBLE, {r.bond_force.size(), M}, bf.data(), true);
  if (!r.contact_offset.empty()) {
    dataset(f, r, "/frames/contact_offset", H5T_NATIVE_INT64, {r.contact_offset.size()}, r.contact_offset.data());
    dataset(f, r, "/frames/contact_i", H5T_NATIVE_INT32, {r.contact_i.size()}, r.contact_i.data());
    dataset(f, r, "/frames/contact_j", H5T_NATIVE_INT32, {r.contact_j.size()}, r.contact_j.data());
    dataset(f, r, "/frames/contact_normal_force", H5T_NATIVE_DOUBLE, {r.contact_force.size()}, r.contact_force.data());
  }

  if (!r.series_time.empty() || !r.series.empty()) {
    dataset(f, r, "/series/time", H5T_NATIVE_DOUBLE, {r.series_time.size()}, r.series_time.data());
    for (const auto& [k, v] : r.series) dataset(f, r, "/series/" + k, H5T_NATIVE_DOUBLE, {v.size()}, v.data());
    for (const auto& [k, v] : r.int_series) dataset(f, r, "/series/" + k, H5T_NATIVE_INT64, {v.size()}, v.data());
  }
  dataset(f, r, "/cracks/time", H5T_NATIVE_DOUBLE, {r.crack_time.size()}, r.crack_time.data());
  dataset(f, r, "/cracks/bond", H5T_NATIVE_INT32, {r.crack_bond.size()}, r.crack_bond.data());
  dataset(f, r, "/cracks/cause", H5T_NATIVE_UINT8, {r.crack_cause.size()}, r.crack_cause.data());
  dataset(f, r, "/cracks/x", H5T_NATIVE_DOUBLE, {r.crack_x.size()}, r.crack_x.data());
  dataset(f, r, "/cracks/z", H5T_NATIVE_DOUBLE, {r.crack_z.size()}, r.crack_z.data());
  H5Fclose(f);
}

// Three equal discs in a triangle (0 and 1 on the base, 2 on top), bonds 0–1, 0–2, 1–2.
// One frame at t=0 with everything intact and one at t=1 with 0–1 cracked by tension and
// 0–2 by shear. No series.
inline RunData three_disc_run() {
  RunData r;
  const double d = 0.1, rad = 0.05;
  r.divisions = {"specimen"};
  r.radius = {rad, rad, rad};
  r.mass = {1, 1, 1};
  r.division = {0, 0, 0};
  r.support = {0, 0, 0};
  r.initial_position = {0, 0, d, 0, d / 2, d * std::numbers::sqrt3 / 2};
  r.bond_i = {0, 0, 1};
  r.bond_j = {1, 2, 2};
  r.bond_division = {0, 0, 0};
  r.rest_length = {d, d, d};
  r.frame_time = {0.0, 1.0};
  r.position = {r.initial_position, r.initial_position};
  r.velocity = {std::vector<double>(6, 0.0), {0, 0, 0.1, 0, 0, 0.2}};
  r.bond_state = {{0, 0, 0}, {1, 2, 0}};
  r.bond_force = {{0, 0, 0}, {0, 0, 50.0}};
  r.crack_time = {0.4, 0.7};
  r.crack_bond = {0, 1};
  r.crack_cause = {1, 2};
  r.crack_x = {d / 2, d / 4};
  r.crack_z = {0, d * std::numbers::sqrt3 / 4};
  return r;
}

// A wall on a row of ground supports: triangular lattice of `cols` × `rows` discs
// (diameter 0.05 m), the left quarter in division "column", the rest "wall"; row 0 is
// the ground (support group 1, division "footing"). Bonds join lattice neighbours of the
// same division. `frames` frames over 1 s, the top sways as a sine; cracks break bonds
// in a fixed order (every third by shear), spread evenly in time. Series of all kinds.
inline RunData wall_run(int cols = 12, int rows = 8, int frames = 11, int cracks = 30) {
  RunData r;
  const double d = 0.05, rad = d / 2, h = d * std::numbers::sqrt3 / 2;
  r.divisions = {"wall", "column", "footing"};
  r.supports = {"ground"};
  for (int row = 0; row < rows; ++row)
    for (int c = 0; c < cols; ++c) {
      const double x = c * d + (row % 2 ? d / 2 : 0), z = row * h;
      r.radius.push_back(rad);
      r.mass.push_back(2.0);
      r.initial_position.insert(r.initial_position.end(), {x, z});
      r.support.push_back(row == 0 ? 1 : 0);
      r.division.push_back(row == 0 ? 2 : (c < cols / 4 ? 1 : 0));
    }
  const int N = cols * rows;
  for (int i = 0; i < N; ++i)
    for (int j = i + 1; j < N; ++j) {
      const double dx = r.initial_position[2 * j] - r.initial_position[2 * i];
      const double dz = r.initial_position[2 * j + 1] - r.initial_position[2 * i + 1];
      const double dist = std::hypot(dx, dz);
      if (dist < 1.01 * d && r.division[i] == r.division[j]) {
        r.bond_i.push_back(i);
        r.bond_j.push_back(j);
        r.bond_division.push_back(r.division[i]);
        r.rest_length.push_back(dist);
      }
    }
  const std::size_t M = r.bond_i.size();
  // Crack k breaks bond (7k + 3) mod M (distinct while M is not a multiple of 7's cycle);
  // time (k + 1) / (cracks + 1) s; every third by shear.
  std::vector<uint8_t> state(M, 0);
  std::vector<double> crack_at(M, INFINITY);
  std::vector<uint8_t> cause_of(M, 0);
  for (int k = 0; k < cracks; ++k) {
    const auto b = static_cast<int32_t>((7 * k + 3) % M);
    if (cause_of[b]) continue;
    const double t = (k + 1.0) / (cracks + 1.0);
    const uint8_t cause = k % 3 == 2 ? 2 : 1;
    r.crack_time.push_back(t);
    r.crack_bond.push_back(b);
    r.crack_cause.push_back(cause);
    r.crack_x.push_back(0.5 * (r.initial_position[2 * r.bond_i[b]] + r.initial_position[2 * r.bond_j[b]]));
    r.crack_z.push_back(0.5 * (r.initial_position[2 * r.bond_i[b] + 1] + r.initial_position[2 * r.bond_j[b] + 1]));
    crack_at[b] = t;
    cause_of[b] = cause;
  }
  const double height = (rows - 1) * h;
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? f / (frames - 1.0) : 0.0;
    r.frame_time.push_back(t);
    std::vector<double> p = r.initial_position, v(2 * N, 0.0);
    for (int i = 0; i < N; ++i) {
      const double zr = r.initial_position[2 * i + 1] / height;
      p[2 * i] += 0.01 * zr * std::sin(2 * std::numbers::pi * t);
      v[2 * i] = 0.01 * zr * 2 * std::numbers::pi * std::cos(2 * std::numbers::pi * t);
    }
    r.position.push_back(p);
    r.velocity.push_back(v);
    std::vector<uint8_t> s(M, 0);
    std::vector<double> force(M, 0.0);
    for (std::size_t b = 0; b < M; ++b) {
      if (crack_at[b] <= t) s[b] = cause_of[b];
      force[b] = 100.0 * std::sin(0.37 * b + t);  // compression where positive
    }
    r.bond_state.push_back(s);
    r.bond_force.push_back(force);
    r.contact_offset.push_back(static_cast<int64_t>(r.contact_i.size()));
    r.contact_i.push_back(0), r.contact_j.push_back(1), r.contact_force.push_back(20.0 * (1 + t));
  }
  r.contact_offset.push_back(static_cast<int64_t>(r.contact_i.size()));

  const int S = 401;
  for (int k = 0; k < S; ++k) {
    const double t = k / (S - 1.0);
    r.series_time.push_back(t);
    r.series["ground_acceleration"].push_back(9.80665 * std::sin(2 * std::numbers::pi * t / 0.2));
    r.series["ground_displacement"].push_back(0.001 * std::sin(2 * std::numbers::pi * t / 0.2));
    r.series["base_shear"].push_back(5000.0 * std::sin(2 * std::numbers::pi * t) * (1 - 0.3 * t));
    r.series["top_displacement"].push_back(0.01 * std::sin(2 * std::numbers::pi * t) + 0.002 * t);
    r.series["kinetic_energy"].push_back(1.0 + std::cos(2 * std::numbers::pi * t));
    r.series["strain_energy"].push_back(1.0 - std::cos(2 * std::numbers::pi * t));
    r.series["platen_force"].push_back(0.0);
    r.series["platen_displacement"].push_back(0.0);
    int64_t nt = 0, ns = 0;
    for (std::size_t c = 0; c < r.crack_time.size(); ++c)
      if (r.crack_time[c] <= t) (r.crack_cause[c] == 1 ? nt : ns) += 1;
    r.int_series["cracks_tension"].push_back(nt);
    r.int_series["cracks_shear"].push_back(ns);
  }
  return r;
}

}  // namespace mdem::reports::test
