// Structure templates of the paper's §4 (specimen, frame, wall, framed wall, RC pier) and
// user-defined geometry, each an Assembly of discs with named divisions, support groups and
// joints between divisions. Pure functions of (spec, seed); no materials, loads or time.
//
// Coordinates: x horizontal, z vertical, metres; the structure stands on z = 0 and starts at
// x = 0 (the footing of a frame may reach beyond, to x < 0). Supports (ground rows, platens)
// are discs of their own division with support group > 0 (solver::Assembly::support).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "solver/assembly.hpp"
#include "structures/geometry.hpp"
#include "structures/packing.hpp"

namespace mdem::structures {

using solver::Assembly;
using solver::JointKind;

enum class PackingKind : uint8_t { triangular, random };

// How the members are packed. A template makes ONE packing over the bounding box of all its
// members and gives each disc the division of the member its centre lies in (paper §2(1)),
// so members meet without gaps or overlaps.
struct PackingSpec {
  PackingKind kind = PackingKind::triangular;
  double diameter = 0.025;                  // [m] lattice disc diameter (triangular)
  SizeDistribution sizes = SizeDistribution::uniform(0.020, 0.030);  // [m] gravel sizes (random)

  static PackingSpec triangular_lattice(double d) { return {PackingKind::triangular, d, SizeDistribution::uniform(0.020, 0.030)}; }
  static PackingSpec random_sizes(double dmin, double dmax) {
    return {PackingKind::random, 0.5 * (dmin + dmax), SizeDistribution::uniform(dmin, dmax)};
  }
  double largest() const { return kind == PackingKind::triangular ? diameter : sizes.largest(); }
  double typical() const { return kind == PackingKind::triangular ? diameter : sizes.mean(); }
  void validate(const std::string& key) const;
};

// Rows of supporting ground discs under z = 0 (support group and division "ground").
// They are bonded to the structure's bottom members, so the structure is held by pore-springs
// that can crack ("the frame separated completely from the supporting ground elements").
struct GroundSpec {
  int rows = 2;            // rows of discs, touching, lattice-stacked
  double margin = 0.1;     // [m] ground beyond each side of the structure
  double diameter = 0.0;   // [m] 0: the lattice diameter (triangular) or the mean size (random)
};

// Lab specimen (paper §4(1), Fig. 4): division "specimen" between rows of platen discs
// (division "platen"; support groups "platen_bottom" under z = 0, "platen_top" over z = height).
struct SpecimenSpec {
  double width = 0.100;      // [m]
  double height = 0.200;     // [m]
  double thickness = 0.100;  // [m] out of plane
  PackingSpec packing = PackingSpec::random_sizes(0.005, 0.010);
  int platen_rows = 2;
  double platen_diameter = 0.0;  // [m] 0: the lattice diameter (triangular) or the smallest size (random)
  JointKind platen_joint = JointKind::bonded;  // bonded: platens glued (tension tests, end friction)
  // Grip the packing itself: the discs whose centres lie within one largest diameter of the top
  // and of the bottom face join the support groups platen_top / platen_bottom. A random packing's
  // faces are ragged, so platen rows alone touch them at a few points (and bond to the top face
  // hardly at all); the virtual lab of the calibration grips this way, and so the specimen
  // scenario reproduces what the material was calibrated on (docs/structures.md).
  bool grip_faces = true;
};

// The free length between the grips of a specimen made with grip_faces: the distance between
// the inner ends of the two gripped bands [m]; and the largest free disc's diameter.
struct SpecimenGrip {
  double free_length = 0.0, band = 0.0;
};
SpecimenGrip grip_specimen_faces(Assembly& a);

// Rigid frame (paper §4(2), Fig. 5): divisions "column_left", "column_right", "beam" and
// "footing", all bonded to each other, footing bonded to the ground. The beam spans the full
// width over the columns; the footing is a strip under both columns and the opening.
struct FrameSpec {
  double span = 3.0;              // [m] outer face to outer face of the columns
  double height = 3.0;            // [m] top of the footing to top of the beam
  double column_width = 0.3;      // [m]
  double beam_depth = 0.3;        // [m]
  double footing_height = 0.2;    // [m] 0: no footing, columns stand on the ground
  double footing_overhang = 0.2;  // [m] footing beyond each column's outer face
  double thickness = 0.3;         // [m] out of plane
  PackingSpec packing;
  GroundSpec ground;
};

// Masonry concrete wall on the ground (paper §4(3), Figs. 6 and 7): division "wall".
struct WallSpec {
  double width = 3.0;       // [m]
  double height = 2.4;      // [m]
  double thickness = 0.2;   // [m] out of plane
  PackingSpec packing;      // triangular: model 1; random: model 2
  GroundSpec ground;
};

// Wall inside a strong frame (paper §4(3), Fig. 8, model 3): divisions "wall",
// "column_left", "column_right", "beam". Frame members bonded to each other; the wall–frame
// interface has no joint by default ("no special joint effects", paper); all three on the
// ground, bonded to it.
struct FramedWallSpec {
  double span = 3.6;          // [m] outer face to outer face of the columns
  double height = 3.0;        // [m] ground to top of the beam
  double column_width = 0.3;  // [m]
  double beam_depth = 0.3;    // [m]
  double thickness = 0.2;     // [m] out of plane
  PackingSpec packing;
  GroundSpec ground;
  JointKind wall_frame_joint = JointKind::none;
};

// Rebar length in the RC pier: full height ("long", Fig. 9) or half height ("short", Fig. 10).
enum class RebarLength : uint8_t { full, half };
// "long" → full, "short" → half; anything else throws InputError naming `key`.
RebarLength rebar_length_from(std::string_view word, const std::string& key = "rebars.length");

struct PierRebars {
  int count = 2;               // bars, evenly spaced between the two cover lines (1: at mid-width)
  double cover = 0.075;        // [m] from each face to the bar axis (disc centres)
  RebarLength length = RebarLength::full;
  double diameter = 0.0;       // [m] rebar disc diameter in a random packing; 0: the mean size
  bool anchored = true;        // bars bonded to the ground (anchorage in the foundation)
  // Stirrups: horizontal lines of rebar discs (division "stirrup") from the first bar line to the
  // last, every `stirrup_lines` metres from half that above the base (0: none). A stirrup line
  // stops at the bar discs it meets and is bonded to them (the hoop hooks around the bars).
  double stirrup_lines = 0.0;  // [m]
};

// RC pier (paper §4(4), Figs. 9 and 10): division "concrete" with vertical bars, division
// "rebar", bonded to each other; concrete (and anchored rebar) bonded to the ground.
struct RcPierSpec {
  double width = 1.0;       // [m]
  double height = 3.0;      // [m]
  double thickness = 0.5;   // [m] out of plane
  PackingSpec packing;
  PierRebars rebars;
  GroundSpec ground;
};

// User-defined geometry: members as shapes, rebars as polylines, joints by division name
// ("ground" names the ground division).
struct Shape {
  std::string division;
  Region region;
};
// Rebar discs along a polyline, only where it runs inside the shapes. In a triangular packing
// the lattice discs the line passes through become rebar discs (diameter = lattice d); in a
// random packing discs of `diameter` are laid touching along the line, from its first point
// (skipping any that would overlap an earlier bar disc at a bend or crossing), and the gravel
// is packed around them.
struct RebarLine {
  std::vector<Point> points;
  std::string division = "rebar";
  double diameter = 0.0;  // [m] random packing only; 0: the mean size
  bool through = false;   // random packing: the packing's discs the line passes through become
                          // its bar discs (as in a lattice), instead of discs laid along it
};
struct JointRule {
  std::string a, b;
  JointKind kind = JointKind::bonded;
};
struct GeometrySpec {
  std::vector<Shape> shapes;  // earlier shapes win where shapes overlap
  std::vector<RebarLine> rebars;
  std::vector<JointRule> joints;
  PackingSpec packing;
  bool ground = true;  // ground rows under the lowest point of the shapes
  GroundSpec ground_spec;
  double thickness = 1.0;  // [m] out of plane
};

Assembly make_specimen(const SpecimenSpec& spec, uint64_t seed);
Assembly make_frame(const FrameSpec& spec, uint64_t seed);
Assembly make_wall(const WallSpec& spec, uint64_t seed);
Assembly make_framed_wall(const FramedWallSpec& spec, uint64_t seed);
Assembly make_rc_pier(const RcPierSpec& spec, uint64_t seed);
Assembly make_geometry(const GeometrySpec& spec, uint64_t seed);

// Benchmark block: nx × nz touching discs of diameter d on a triangular lattice (every row
// nx discs, odd rows shifted by d/2), division "block", with `support_rows` rows of ground
// (group "ground", bonded) or of platens below and above (groups "platen_bottom",
// "platen_top", division "platen", bonded), or none. 10^6 discs in a few tens of ms.
enum class BlockSupport : uint8_t { none, ground, platens };
Assembly triangular_block(int64_t nx, int64_t nz, double d, BlockSupport support = BlockSupport::ground,
                          int support_rows = 1);

}  // namespace mdem::structures
