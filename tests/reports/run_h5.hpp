// Writes small run.h5 files for the reports tests through h5/file.hpp, following
// docs/output.md, so that reports/ is tested without the solver.
#pragma once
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

#include "h5/file.hpp"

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
  std::vector<std::string> lost_discs;  // /meta/lost_discs when not empty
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

// One dataset of the contract, unless the test asked to omit it; its top group made first.
template <class T>
void dataset(h5::File& f, const RunData& r, const std::string& name, const std::vector<T>& data,
             std::vector<hsize_t> dims = {}) {
  if (r.omit.count(name)) return;
  f.group(name.substr(0, name.find('/', 1)));
  f.write(name, data, std::move(dims));
}

inline void strings(h5::File& f, const RunData& r, const std::string& name, const std::vector<std::string>& v) {
  if (r.omit.count(name)) return;
  f.group(name.substr(0, name.find('/', 1)));
  f.write_strings(name, v);
}

template <class T>
std::vector<T> flatten(const std::vector<std::vector<T>>& rows) {
  std::vector<T> out;
  for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

}  // namespace detail

// Through the one HDF5 layer (h5/file.hpp) the solver writes with, but without the solver.
inline void write_run(const std::string& path, const RunData& r) {
  using namespace detail;
  h5::File f(path, h5::File::Mode::create);
  if (!r.omit.count("/meta")) {
    f.group("/meta");
    for (const auto& [k, v] : r.meta_strings) f.attr("/meta", k, v);
    for (const auto& [k, v] : r.meta_doubles) f.attr("/meta", k, v);
    for (const auto& [k, v] : r.meta_ints) f.attr("/meta", k, v);
  }
  const hsize_t N = r.radius.size(), M = r.bond_i.size(), F = r.frame_time.size();
  if (!r.lost_discs.empty()) strings(f, r, "/meta/lost_discs", r.lost_discs);
  strings(f, r, "/divisions/name", r.divisions);
  if (!r.supports.empty()) strings(f, r, "/supports/name", r.supports);
  dataset(f, r, "/particles/radius", r.radius);
  dataset(f, r, "/particles/mass", r.mass);
  dataset(f, r, "/particles/division", r.division);
  dataset(f, r, "/particles/support", r.support);
  dataset(f, r, "/particles/initial_position", r.initial_position, {r.initial_position.size() / 2, 2});
  dataset(f, r, "/bonds/i", r.bond_i);
  dataset(f, r, "/bonds/j", r.bond_j);
  dataset(f, r, "/bonds/rest_length", r.rest_length);
  dataset(f, r, "/bonds/division", r.bond_division);
  std::vector<int32_t> conn;
  for (std::size_t b = 0; b < M; ++b) conn.insert(conn.end(), {r.bond_i[b], r.bond_j[b]});
  dataset(f, r, "/bonds/connectivity", conn, {M, 2});

  dataset(f, r, "/frames/time", r.frame_time);
  dataset(f, r, "/frames/position", flatten(r.position), {r.position.size(), N, 2});
  if (!r.velocity.empty()) dataset(f, r, "/frames/velocity", flatten(r.velocity), {r.velocity.size(), N, 2});
  dataset(f, r, "/frames/rotation", std::vector<double>(F * N, 0.0), {F, N});
  dataset(f, r, "/frames/bond_state", flatten(r.bond_state), {r.bond_state.size(), M});
  if (!r.bond_force.empty()) dataset(f, r, "/frames/bond_normal_force", flatten(r.bond_force), {r.bond_force.size(), M});
  if (!r.contact_offset.empty()) {
    dataset(f, r, "/frames/contact_offset", r.contact_offset);
    dataset(f, r, "/frames/contact_i", r.contact_i);
    dataset(f, r, "/frames/contact_j", r.contact_j);
    dataset(f, r, "/frames/contact_normal_force", r.contact_force);
  }

  if (!r.series_time.empty() || !r.series.empty()) {
    dataset(f, r, "/series/time", r.series_time);
    for (const auto& [k, v] : r.series) dataset(f, r, "/series/" + k, v);
    for (const auto& [k, v] : r.int_series) dataset(f, r, "/series/" + k, v);
  }
  dataset(f, r, "/cracks/time", r.crack_time);
  dataset(f, r, "/cracks/bond", r.crack_bond);
  dataset(f, r, "/cracks/cause", r.crack_cause);
  dataset(f, r, "/cracks/x", r.crack_x);
  dataset(f, r, "/cracks/z", r.crack_z);
  f.close();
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
