// RunFile: the one reader of run.h5 in reports/, named after docs/output.md.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mdem::reports {

// /meta attributes (docs/output.md). Absent attributes keep these defaults; the
// `has_*` flags say whether the writer gave them.
struct RunMeta {
  std::string version, scenario, scenario_name, dt_criterion, created, status;
  int64_t seed = 0, steps = 0, threads = 0;
  double dt = 0;                 // s
  double thickness = 0;          // m, 0 when absent
  double end_time = 0;           // s, requested
  double step_loop_seconds = 0;  // s
  double mean_interactions = 0;  // bonds + contacts per step
  bool complete = false;
  bool has_complete = false;
  std::vector<std::string> warnings;
  std::vector<std::string> facts;     // /meta/facts: what the input built (reinforcement, cap)
  std::vector<std::string> lost;      // /meta/lost_discs: discs that fell off the model, frozen
  double actuator_height = 0;         // m, /meta actuator_height: where a pushover's actuator acts; 0 without one
};

// /cracks/*: one row per pore-spring that broke.
struct CrackEvents {
  std::vector<double> time;    // s
  std::vector<int32_t> bond;   // index into /bonds/*
  std::vector<uint8_t> cause;  // 1 tension, 2 shear
  std::vector<double> x, z;    // m, bond midpoint at breaking
  std::size_t size() const { return time.size(); }
};

// Contacts (overlapping disc pairs) of one frame.
struct FrameContacts {
  std::vector<int32_t> i, j;
  std::vector<double> normal_force;  // N, positive in compression
};

// Opens run.h5 and reads the static model (particles, bonds, divisions, frame times) at
// once; frames, series and cracks are read when asked. Every failure is an InputError
// whose message is one line starting with the file name, e.g.
// "run.h5: missing dataset /frames/bond_state" or "x.h5: not an HDF5 file".
// HDF5's automatic error printing is switched off while a RunFile works and restored after.
class RunFile {
 public:
  explicit RunFile(const std::string& path);
  ~RunFile();
  RunFile(RunFile&&) noexcept;
  RunFile& operator=(RunFile&&) noexcept;
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  const std::string& path() const { return path_; }
  const RunMeta& meta() const { return meta_; }

  std::size_t particle_count() const { return radius_.size(); }
  std::size_t bond_count() const { return bond_i_.size(); }
  std::size_t frame_count() const { return frame_time_.size(); }
  std::size_t division_count() const { return division_names_.size(); }

  const std::vector<std::string>& division_names() const { return division_names_; }
  // /divisions/material and /divisions/properties (empty when the run file has none).
  const std::vector<std::string>& division_materials() const { return division_materials_; }
  const std::vector<std::string>& division_properties() const { return division_properties_; }
  // /divisions/micro/<name> [D] (empty when absent): the micro-parameters the run used.
  std::vector<double> division_micro(const std::string& name) const;
  const std::vector<std::string>& support_names() const { return support_names_; }
  const std::vector<double>& radius() const { return radius_; }               // m [N]
  const std::vector<double>& mass() const { return mass_; }                   // kg [N] (empty if absent)
  const std::vector<int32_t>& particle_division() const { return division_; }  // [N]
  const std::vector<int32_t>& support() const { return support_; }            // [N] (zeros if absent)
  const std::vector<double>& initial_position() const { return initial_position_; }  // [2N] x0,z0,x1,z1..
  const std::vector<int32_t>& bond_i() const { return bond_i_; }
  const std::vector<int32_t>& bond_j() const { return bond_j_; }
  const std::vector<int32_t>& bond_division() const { return bond_division_; }
  const std::vector<double>& bond_rest_length() const { return bond_rest_length_; }  // m [M]
  const std::vector<double>& frame_times() const { return frame_time_; }             // s [F]

  // Per frame f < frame_count(). Position and velocity are interleaved [2N].
  std::vector<double> frame_position(std::size_t f) const;
  std::vector<uint8_t> frame_bond_state(std::size_t f) const;
  bool has_frame_velocity() const;
  std::vector<double> frame_velocity(std::size_t f) const;  // empty when absent
  bool has_frame_bond_normal_force() const;
  std::vector<double> frame_bond_normal_force(std::size_t f) const;  // empty when absent
  bool has_frame_contacts() const;
  FrameContacts frame_contacts(std::size_t f) const;  // empty when absent

  // /series/<name>, read as double whatever the stored type, cut to the length of
  // /series/time when the writer stopped between appends.
  bool has_series(const std::string& name) const;
  const std::vector<double>& series_time() const;  // empty when /series/time is absent
  std::vector<double> series(const std::string& name) const;  // throws when absent
  // [S,D] series such as division_cracks_tension; rows of `columns` values.
  std::vector<double> series_matrix(const std::string& name, std::size_t& columns) const;

  const CrackEvents& cracks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  RunMeta meta_;
  std::vector<std::string> division_materials_, division_properties_;
  std::vector<std::pair<std::string, std::vector<double>>> division_micro_;
  std::vector<std::string> division_names_, support_names_;
  std::vector<double> radius_, mass_, initial_position_, bond_rest_length_, frame_time_;
  std::vector<int32_t> division_, support_, bond_i_, bond_j_, bond_division_;
};

}  // namespace mdem::reports
