// Geometry of a model before materials and loads: what structures/ builds (paper §2(1)).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mdem::solver {

// How two divisions that meet are bonded (paper §4(3): "no special joint effects").
enum class JointKind : uint8_t {
  none = 0,    // no pore-springs across the interface, contacts only
  bonded = 1,  // pore-springs across it, with the weaker of the two divisions' parameters
};

struct Joint {
  int32_t a = 0, b = 0;  // division indices
  JointKind kind = JointKind::none;
};

// Discs of one structure, structure-of-arrays, SI units. Divisions carry member names
// (wall, column_left, beam, footing, rebar, ...) so reports can give damage per member.
// Pairs of different divisions not listed in `joints` get no pore-springs.
struct Assembly {
  double thickness = 1.0;                   // out-of-plane thickness t [m]
  std::vector<double> x, z, radius;         // centre [m], radius [m]
  std::vector<int32_t> division;            // index into division_names
  std::vector<int32_t> support;             // 0: free; g > 0: member of support group support_names[g-1]
  std::vector<std::string> division_names;  // member names
  std::vector<std::string> support_names;   // e.g. "ground", "platen_top", "platen_bottom"
  std::vector<Joint> joints;

  std::size_t size() const { return x.size(); }
  void add(double xi, double zi, double ri, int32_t div, int32_t sup = 0) {
    x.push_back(xi); z.push_back(zi); radius.push_back(ri); division.push_back(div); support.push_back(sup);
  }
  // Index of a division by name, adding it if new.
  int32_t division_index(const std::string& name) {
    for (std::size_t k = 0; k < division_names.size(); ++k)
      if (division_names[k] == name) return static_cast<int32_t>(k);
    division_names.push_back(name);
    return static_cast<int32_t>(division_names.size() - 1);
  }
  // Support group number (1-based) by name, adding it if new.
  int32_t support_index(const std::string& name) {
    for (std::size_t k = 0; k < support_names.size(); ++k)
      if (support_names[k] == name) return static_cast<int32_t>(k + 1);
    support_names.push_back(name);
    return static_cast<int32_t>(support_names.size());
  }
};

}  // namespace mdem::solver
