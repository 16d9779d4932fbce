// Templates: divisions, supports, joints, rebars and user geometry (docs/structures.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <string>

#include "mdem/input_error.hpp"
#include "structures/measure.hpp"
#include "structures/templates.hpp"

namespace ms = mdem::structures;
using mdem::solver::Assembly;
using mdem::solver::JointKind;

namespace {

int32_t div_of(const Assembly& a, const std::string& name) {
  for (std::size_t k = 0; k < a.division_names.size(); ++k)
    if (a.division_names[k] == name) return static_cast<int32_t>(k);
  return -1;
}

std::vector<std::size_t> members(const Assembly& a, const std::string& name) {
  std::vector<std::size_t> out;
  const int32_t d = div_of(a, name);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.division[i] == d) out.push_back(i);
  return out;
}

int32_t group_of(const Assembly& a, const std::string& name) {
  for (std::size_t k = 0; k < a.support_names.size(); ++k)
    if (a.support_names[k] == name) return static_cast<int32_t>(k + 1);
  return -1;
}

std::set<std::string> names(const Assembly& a) { return {a.division_names.begin(), a.division_names.end()}; }

// Joints as "a|b:kind" with a < b, so the test reads like the spec.
std::set<std::string> joints(const Assembly& a) {
  std::set<std::string> out;
  for (const auto& j : a.joints) {
    std::string p = a.division_names[j.a], q = a.division_names[j.b];
    if (q < p) std::swap(p, q);
    out.insert(p + "|" + q + (j.kind == JointKind::bonded ? ":bonded" : ":none"));
  }
  return out;
}

// The structure sits on its supports: each listed disc's nearest support disc is at contact.
int touching_support(const Assembly& a, const std::vector<std::size_t>& discs) {
  int n = 0;
  for (std::size_t i : discs) {
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (a.support[j] == 0) continue;
      const double gap = std::hypot(a.x[i] - a.x[j], a.z[i] - a.z[j]) - a.radius[i] - a.radius[j];
      if (std::abs(gap) < 1e-9 * a.radius[i]) { ++n; break; }
    }
  }
  return n;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Every template keeps discs of different divisions (and supports) apart: the requirement is
// overlap ≤ 1% of the smaller radius; packings are built tangent, so it is round-off.
constexpr double kMaxOverlap = 0.01;

}  // namespace

// With grip_faces (the default) the specimen's own discs within one largest diameter of each
// face join the platen groups, as in the calibration's virtual lab: the free discs are the rest,
// and the free length is the height less the two bands.
TEST(Specimen, GripFacesPutsTheFaceBandsIntoThePlatens) {
  ms::SpecimenSpec spec;
  spec.grip_faces = false;
  const Assembly loose = ms::make_specimen(spec, 1);
  spec.grip_faces = true;
  const Assembly a = ms::make_specimen(spec, 1);
  ASSERT_EQ(a.size(), loose.size());
  const int32_t below = group_of(a, "platen_bottom"), above = group_of(a, "platen_top");
  double zlo = 1e300, zhi = -1e300, dmax = 0.0;
  for (std::size_t i = 0; i < loose.size(); ++i)
    if (loose.support[i] == 0) {
      zlo = std::min(zlo, loose.z[i] - loose.radius[i]);
      zhi = std::max(zhi, loose.z[i] + loose.radius[i]);
      dmax = std::max(dmax, 2.0 * loose.radius[i]);
    }
  int gripped = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (loose.support[i] != 0) {
      EXPECT_EQ(a.support[i], loose.support[i]);
      continue;
    }
    const bool top = loose.z[i] > zhi - dmax, bottom = loose.z[i] < zlo + dmax;
    EXPECT_EQ(a.support[i], top ? above : bottom ? below : 0) << "disc " << i;
    gripped += top || bottom;
  }
  EXPECT_GT(gripped, 20);  // ≈ 13 discs of 7.5 mm across 100 mm, one band deep, at each face
  Assembly copy = loose;
  EXPECT_NEAR(ms::grip_specimen_faces(copy).free_length, (zhi - dmax) - (zlo + dmax), 1e-15);
}

TEST(Specimen, RandomSpecimenBetweenPlatens) {
  ms::SpecimenSpec spec;  // 100 × 200 mm, random 5–10 mm
  spec.grip_faces = false;  // the platen rows alone (the grip: next test)
  const Assembly a = ms::make_specimen(spec, 1);
  EXPECT_EQ(names(a), (std::set<std::string>{"specimen", "platen"}));
  EXPECT_EQ(joints(a), (std::set<std::string>{"platen|specimen:bonded"}));
  EXPECT_DOUBLE_EQ(a.thickness, 0.1);
  const int32_t below = group_of(a, "platen_bottom"), above = group_of(a, "platen_top");
  ASSERT_GT(below, 0);
  ASSERT_GT(above, 0);
  int nb = 0, na = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.support[i] == below) { ++nb; EXPECT_LT(a.z[i], 0.0); }
    if (a.support[i] == above) { ++na; EXPECT_GT(a.z[i], spec.height); }
    if (a.support[i] == 0) {  // specimen discs lie within its faces (bottom: resting on platen discs)
      EXPECT_GE(a.x[i] - a.radius[i], -1e-12);
      EXPECT_LE(a.x[i] + a.radius[i], spec.width + 1e-12);
      EXPECT_LE(a.z[i] + a.radius[i], spec.height + 1e-12);
    }
  }
  EXPECT_GT(nb, 30);  // two rows across 100 mm of 5 mm discs
  EXPECT_GT(na, 30);
  EXPECT_LE(ms::max_overlap_ratio(a), kMaxOverlap);
  const double phi = ms::packing_fraction(a, ms::Rect{0.0, 0.0, spec.width, spec.height}.inset(0.010));
  EXPECT_GE(phi, 0.80);
  std::printf("specimen: %zu discs, phi %.4f\n", a.size(), phi);
}

TEST(Specimen, TriangularPlatensContinueTheLattice) {
  ms::SpecimenSpec spec;
  spec.packing = ms::PackingSpec::triangular_lattice(0.005);
  const Assembly a = ms::make_specimen(spec, 1);
  EXPECT_LE(ms::max_overlap_ratio(a), 1e-9);
  const auto sp = members(a, "specimen");
  // The lowest specimen row touches the bottom platen, the highest the top platen.
  std::vector<std::size_t> bottom, top;
  double zmax = 0.0;
  for (std::size_t i : sp) zmax = std::max(zmax, a.z[i]);
  for (std::size_t i : sp) {
    if (a.z[i] < 0.005) bottom.push_back(i);
    if (a.z[i] > zmax - 1e-9) top.push_back(i);
  }
  EXPECT_EQ(touching_support(a, bottom), static_cast<int>(bottom.size()));
  EXPECT_EQ(touching_support(a, top), static_cast<int>(top.size()));
  EXPECT_LE(zmax + 0.0025, spec.height + 1e-12);
}

TEST(Frame, MembersJointsAndGround) {
  const ms::FrameSpec spec;
  const Assembly a = ms::make_frame(spec, 1);
  EXPECT_EQ(names(a), (std::set<std::string>{"column_left", "column_right", "beam", "footing", "ground"}));
  EXPECT_EQ(joints(a), (std::set<std::string>{"beam|column_left:bonded", "beam|column_right:bonded",
                                              "column_left|footing:bonded", "column_right|footing:bonded",
                                              "footing|ground:bonded"}));
  const int32_t g = group_of(a, "ground");
  ASSERT_GT(g, 0);
  for (std::size_t i : members(a, "ground")) {
    EXPECT_EQ(a.support[i], g);
    EXPECT_LT(a.z[i], 0.0);
  }
  // Divisions by centre: each member's discs lie in its rectangle.
  const double hf = spec.footing_height, top = hf + spec.height, soffit = top - spec.beam_depth, tol = 1e-9;
  for (std::size_t i : members(a, "column_left"))
    EXPECT_TRUE(a.x[i] <= spec.column_width + tol && a.z[i] >= hf - tol && a.z[i] <= soffit + tol);
  for (std::size_t i : members(a, "column_right"))
    EXPECT_TRUE(a.x[i] >= spec.span - spec.column_width - tol && a.z[i] >= hf - tol && a.z[i] <= soffit + tol);
  for (std::size_t i : members(a, "beam")) EXPECT_TRUE(a.z[i] >= soffit - tol && a.z[i] <= top + tol);
  for (std::size_t i : members(a, "footing"))
    EXPECT_TRUE(a.z[i] <= hf + tol && a.x[i] >= -spec.footing_overhang - tol);
  for (const char* m : {"column_left", "column_right", "beam", "footing"}) EXPECT_GT(members(a, m).size(), 500u) << m;
  // The footing stands on the ground: its whole bottom row touches ground discs.
  std::vector<std::size_t> base;
  for (std::size_t i : members(a, "footing"))
    if (a.z[i] < 0.02) base.push_back(i);
  EXPECT_EQ(touching_support(a, base), static_cast<int>(base.size()));
  EXPECT_LE(ms::max_overlap_ratio(a), kMaxOverlap);
}

TEST(Frame, RandomPackingWithoutFootingStandsOnColumns) {
  ms::FrameSpec spec;
  spec.footing_height = 0.0;
  spec.packing = ms::PackingSpec::random_sizes(0.02, 0.03);
  const Assembly a = ms::make_frame(spec, 4);
  EXPECT_EQ(names(a), (std::set<std::string>{"column_left", "column_right", "beam", "ground"}));
  EXPECT_EQ(joints(a), (std::set<std::string>{"beam|column_left:bonded", "beam|column_right:bonded",
                                              "column_left|ground:bonded", "column_right|ground:bonded"}));
  EXPECT_LE(ms::max_overlap_ratio(a), kMaxOverlap);
}

TEST(Wall, TriangularWallOnBondedGround) {
  const ms::WallSpec spec;
  const Assembly a = ms::make_wall(spec, 1);
  EXPECT_EQ(names(a), (std::set<std::string>{"wall", "ground"}));
  EXPECT_EQ(joints(a), (std::set<std::string>{"ground|wall:bonded"}));
  const auto wall = members(a, "wall");
  // 3.0 m × 2.4 m of 25 mm discs: 120 or 119 per row, 110 rows.
  EXPECT_EQ(wall.size(), 55u * 120u + 55u * 119u);
  std::vector<std::size_t> base;
  for (std::size_t i : wall)
    if (a.z[i] < 0.02) base.push_back(i);
  EXPECT_EQ(touching_support(a, base), static_cast<int>(base.size()));
  // Lattice and ground rows: round-off overlaps only.
  EXPECT_LE(ms::max_overlap_ratio(a), 1e-9);
  const double phi = ms::packing_fraction(a, ms::Rect{0.0, 0.0, spec.width, spec.height}.inset(0.025));
  EXPECT_NEAR(phi, 0.9069, 0.005);  // window not aligned to lattice periods: ±half a row strip
}

TEST(Wall, RandomWallIsDenseAndRestsOnTheGround) {
  ms::WallSpec spec;
  spec.packing = ms::PackingSpec::random_sizes(0.02, 0.03);
  const auto t0 = std::chrono::steady_clock::now();
  const Assembly a = ms::make_wall(spec, 2);
  const double t = seconds_since(t0);
  EXPECT_LE(ms::max_overlap_ratio(a), kMaxOverlap);
  const double phi = ms::packing_fraction(a, ms::Rect{0.0, 0.0, spec.width, spec.height}.inset(0.03));
  EXPECT_GE(phi, 0.80);
  // Deposited on the ground row: the first layer rests on ground discs. A resting disc takes at
  // most d_max of the width, so at least 3 m / 30 mm = 100 fit if all touched; measured 99, and
  // 80 leaves room for other seeds.
  std::vector<std::size_t> base;
  for (std::size_t i : members(a, "wall"))
    if (a.z[i] < 0.03) base.push_back(i);
  const int touching = touching_support(a, base);
  std::printf("random wall: %d of %zu discs below 30 mm touch the ground\n", touching, base.size());
  EXPECT_GE(touching, 80);
  std::printf("random wall 3 x 2.4 m, 20-30 mm: %zu discs, phi %.4f, %.3f s\n", a.size(), phi, t);
}

TEST(FramedWall, WallFrameInterfaceHasNoJoint) {
  const Assembly a = ms::make_framed_wall({}, 1);
  EXPECT_EQ(names(a), (std::set<std::string>{"wall", "column_left", "column_right", "beam", "ground"}));
  EXPECT_EQ(joints(a), (std::set<std::string>{"beam|column_left:bonded", "beam|column_right:bonded",
                                              "column_left|wall:none", "column_right|wall:none", "beam|wall:none",
                                              "ground|wall:bonded", "column_left|ground:bonded",
                                              "column_right|ground:bonded"}));
  for (const char* m : {"wall", "column_left", "column_right", "beam"}) EXPECT_GT(members(a, m).size(), 1000u) << m;
  EXPECT_GT(members(a, "ground").size(), 200u);
  EXPECT_LE(ms::max_overlap_ratio(a), 1e-9);
}

TEST(RcPier, LongRebarsAtTheCoverOverFullHeight) {
  const ms::RcPierSpec spec;  // 1 × 3 m, 25 mm lattice, 2 bars at 75 mm cover
  const Assembly a = ms::make_rc_pier(spec, 1);
  EXPECT_EQ(names(a), (std::set<std::string>{"concrete", "rebar", "ground"}));
  EXPECT_EQ(joints(a), (std::set<std::string>{"concrete|rebar:bonded", "concrete|ground:bonded", "ground|rebar:bonded"}));
  const double d = 0.025;
  std::vector<std::size_t> left, right;
  for (std::size_t i : members(a, "rebar")) {
    // Lattice discs the bar axis passes through: centres within d/2 of it.
    if (std::abs(a.x[i] - 0.075) <= 0.5 * d + 1e-9) left.push_back(i);
    else if (std::abs(a.x[i] - 0.925) <= 0.5 * d + 1e-9) right.push_back(i);
    else ADD_FAILURE() << "rebar disc at x = " << a.x[i];
  }
  for (auto* bar : {&left, &right}) {
    ASSERT_FALSE(bar->empty());
    std::sort(bar->begin(), bar->end(), [&](std::size_t p, std::size_t q) { return a.z[p] < a.z[q]; });
    EXPECT_LT(a.z[bar->front()], d);
    EXPECT_GT(a.z[bar->back()], spec.height - d);
    // A continuous bar: consecutive discs are touching lattice neighbours.
    for (std::size_t k = 1; k < bar->size(); ++k)
      EXPECT_LE(std::hypot(a.x[(*bar)[k]] - a.x[(*bar)[k - 1]], a.z[(*bar)[k]] - a.z[(*bar)[k - 1]]), d * (1 + 1e-9));
  }
}

TEST(RcPier, ShortRebarsEndAtHalfHeight) {
  ms::RcPierSpec spec;
  spec.rebars.length = ms::RebarLength::half;
  const Assembly a = ms::make_rc_pier(spec, 1);
  double zmax = 0.0;
  for (std::size_t i : members(a, "rebar")) zmax = std::max(zmax, a.z[i]);
  // Lattice bar: the last disc within d/2 of the axis end at H/2, and rows are √3/2·d apart.
  EXPECT_LE(zmax, 0.5 * spec.height + 0.0125 + 1e-9);
  EXPECT_GE(zmax, 0.5 * spec.height - 0.025);
}

TEST(RcPier, RandomPackingGrowsAroundTheRebars) {
  ms::RcPierSpec spec;
  spec.packing = ms::PackingSpec::random_sizes(0.02, 0.03);
  spec.rebars.length = ms::RebarLength::half;
  spec.rebars.count = 3;
  spec.rebars.cover = 0.1;
  const Assembly a = ms::make_rc_pier(spec, 5);
  const auto bars = members(a, "rebar");
  std::set<double> axes;
  double zmax = 0.0;
  for (std::size_t i : bars) {
    axes.insert(a.x[i]);
    zmax = std::max(zmax, a.z[i]);
    EXPECT_DOUBLE_EQ(a.radius[i], 0.0125);  // the mean size
  }
  // Three bars exactly at the cover lines and mid-width.
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_NEAR(*axes.begin(), 0.1, 1e-12);
  EXPECT_NEAR(*std::next(axes.begin()), 0.5, 1e-12);
  EXPECT_NEAR(*axes.rbegin(), 0.9, 1e-12);
  EXPECT_LE(zmax, 1.5 + 1e-12);
  EXPECT_GT(zmax, 1.5 - 0.025);
  EXPECT_EQ(bars.size(), 3u * 60u);  // 1.5 m / 25 mm, the first at d/2
  // No concrete disc overlaps a bar disc by more than 1%, nor any two other discs.
  EXPECT_LE(ms::max_overlap_ratio(a), kMaxOverlap);
  // The packing grew around the bars, so concrete sits close on both sides: within a 5% gap
  // (a bonding range α = 1.05) of 2/3 of the bar discs, measured; discs of 20–30 mm beside
  // 25 mm bar discs cannot touch every one. Without growing around them (replacing the
  // overlapped discs afterwards) it was under 10%.
  const int32_t concrete = div_of(a, "concrete");
  int both = 0;
  for (std::size_t i : bars) {
    bool l = false, r = false;
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (a.division[j] != concrete) continue;
      const double gap = std::hypot(a.x[i] - a.x[j], a.z[i] - a.z[j]) - a.radius[i] - a.radius[j];
      if (gap < 0.05 * (a.radius[i] + a.radius[j])) (a.x[j] < a.x[i] ? l : r) = true;
    }
    both += l && r;
  }
  EXPECT_GT(both, static_cast<int>(0.5 * bars.size()));
  std::printf("random pier: %d of %zu bar discs have concrete on both sides\n", both, bars.size());
}

// Stirrups are lines of the packing's own discs, so the packing is the one without stirrups disc
// for disc, only relabelled; each line runs from one bar line to the other as a chain of
// neighbours within the bonding range (α = 1.5 in the bundled materials), and stops at the bar
// discs, which stay the bars'. Random (67–134 mm) and lattice (50 mm) packings.
TEST(RcPier, StirrupsAreLinesOfThePackingsDiscsBetweenTheBars) {
  for (const bool random : {true, false}) {
    ms::RcPierSpec plain;
    plain.packing = random ? ms::PackingSpec::random_sizes(0.067, 0.134) : ms::PackingSpec::triangular_lattice(0.05);
    ms::RcPierSpec spec = plain;
    spec.rebars.stirrup_lines = 0.3;
    const Assembly a = ms::make_rc_pier(spec, 3), b = ms::make_rc_pier(plain, 3);
    ASSERT_EQ(a.size(), b.size());
    const int32_t stirrup = div_of(a, "stirrup"), rebar = div_of(a, "rebar");
    ASSERT_GE(stirrup, 0);
    EXPECT_EQ(members(a, "rebar"), members(b, "rebar"));  // the bars keep every disc
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a.x[i], b.x[i]);
      EXPECT_EQ(a.z[i], b.z[i]);
      if (a.division[i] != stirrup) {
        EXPECT_EQ(a.division_names[a.division[i]], b.division_names[b.division[i]]) << i;
      }
    }
    EXPECT_TRUE(joints(a).count("concrete|stirrup:bonded") && joints(a).count("rebar|stirrup:bonded"));
    // Lines at 0.15, 0.45, … 2.85 m: below the top less one disc.
    const int lines = 10;
    std::vector<std::vector<std::size_t>> line(lines);
    for (std::size_t i : members(a, "stirrup")) {
      const int k = static_cast<int>(std::lround((a.z[i] - 0.15) / 0.3));
      ASSERT_TRUE(k >= 0 && k < lines) << a.z[i];
      // Random: within the largest diameter of the line; lattice: on the row nearest it (rows
      // √3/2·d apart, so within d·√3/4).
      EXPECT_LE(std::abs(a.z[i] - (0.15 + 0.3 * k)), (random ? 0.134 : 0.05 * std::sqrt(3.0) / 4.0) * (1 + 1e-9))
          << (random ? "random" : "lattice");
      EXPECT_GT(a.x[i], 0.075);
      EXPECT_LT(a.x[i], 0.925);
      line[static_cast<std::size_t>(k)].push_back(i);
    }
    const double alpha = 1.5;
    double cos2 = 0.0;  // mean cos² of the links' angle to the line: the share of a link's
    int links = 0;      // axial stiffness that acts along the stirrup
    for (int k = 0; k < lines; ++k) {
      auto& l = line[static_cast<std::size_t>(k)];
      ASSERT_GE(l.size(), 3u) << "line " << k;
      std::sort(l.begin(), l.end(), [&](std::size_t p, std::size_t q) { return a.x[p] < a.x[q]; });
      auto near = [&](std::size_t p, std::size_t q) {
        return std::hypot(a.x[p] - a.x[q], a.z[p] - a.z[q]) < alpha * (a.radius[p] + a.radius[q]);
      };
      for (std::size_t m = 1; m < l.size(); ++m) {
        EXPECT_TRUE(near(l[m - 1], l[m])) << "line " << k << " breaks at x = " << a.x[l[m]];
        const double dx = a.x[l[m]] - a.x[l[m - 1]], dz = a.z[l[m]] - a.z[l[m - 1]];
        cos2 += dx * dx / (dx * dx + dz * dz);
        ++links;
      }
      // Each end reaches a bar disc (the hoop hooks around the bar).
      for (std::size_t end : {l.front(), l.back()}) {
        bool hooked = false;
        for (std::size_t j = 0; j < a.size(); ++j) hooked = hooked || (a.division[j] == rebar && near(end, j));
        EXPECT_TRUE(hooked) << (random ? "random" : "lattice") << " line " << k << " end at x = " << a.x[end];
      }
    }
    cos2 /= links;
    std::printf("%s: %zu stirrup discs, mean cos² of a link to its line %.3f\n", random ? "random" : "lattice",
                members(a, "stirrup").size(), cos2);
    // A lattice row is straight; a random chain zigzags a little (measured 0.880: a mean angle of
    // about 20°).
    EXPECT_GT(cos2, random ? 0.75 : 1.0 - 1e-12) << (random ? "random" : "lattice");
  }
  // Four bar lines (a column with bars on its side faces too): each stirrup line crosses the two
  // inner bars, whose discs stay the bars', and has discs in each of the three bays between them.
  for (const bool random : {true, false}) {
    ms::RcPierSpec spec;
    spec.width = 0.55;
    spec.height = 1.7;
    spec.packing = random ? ms::PackingSpec::random_sizes(0.0335, 0.067) : ms::PackingSpec::triangular_lattice(0.05);
    spec.rebars.count = 4;
    spec.rebars.cover = 0.062;
    spec.rebars.stirrup_lines = 0.11;
    const Assembly a = ms::make_rc_pier(spec, 1);
    const double pitch = (0.55 - 2 * 0.062) / 3.0;
    std::vector<std::set<int>> bays(15);  // line k → the bays (0, 1, 2) its discs are in
    for (std::size_t i : members(a, "stirrup")) {
      const auto k = static_cast<std::size_t>(std::lround((a.z[i] - 0.055) / 0.11));
      ASSERT_LT(k, bays.size());
      bays[k].insert(static_cast<int>(std::floor((a.x[i] - 0.062) / pitch)));
    }
    for (std::size_t k = 0; k < 15; ++k)
      EXPECT_EQ(bays[k], (std::set<int>{0, 1, 2})) << (random ? "random" : "lattice") << " line " << k;
  }
  ms::RcPierSpec one;
  one.rebars.count = 1;
  one.rebars.stirrup_lines = 0.3;
  EXPECT_THROW(ms::make_rc_pier(one, 1), mdem::InputError);
}

TEST(RcPier, RebarLengthWords) {
  EXPECT_EQ(ms::rebar_length_from("long"), ms::RebarLength::full);
  EXPECT_EQ(ms::rebar_length_from("short"), ms::RebarLength::half);
  EXPECT_THROW(ms::rebar_length_from("medium"), mdem::InputError);
}

TEST(Geometry, UserShapesRebarsAndJoints) {
  ms::GeometrySpec spec;
  spec.shapes = {{"slab", ms::Region::rectangle(0.0, 0.0, 2.0, 0.3)},
                 {"knee", ms::Region{{{0.0, 0.3}, {0.8, 0.3}, {0.0, 1.1}}}}};
  spec.rebars = {{{{0.05, 0.05}, {1.9, 0.05}}, "rebar", 0.0},
                 {{{0.05, 0.05}, {0.05, 0.9}, {0.6, 0.35}}, "tie", 0.0}};
  spec.joints = {{"slab", "knee", JointKind::bonded},
                 {"ground", "slab", JointKind::bonded},
                 {"slab", "rebar", JointKind::bonded},
                 {"knee", "tie", JointKind::bonded},
                 {"rebar", "tie", JointKind::bonded}};
  spec.packing = ms::PackingSpec::triangular_lattice(0.02);
  const Assembly a = ms::make_geometry(spec, 1);
  EXPECT_EQ(names(a), (std::set<std::string>{"slab", "knee", "rebar", "tie", "ground"}));
  EXPECT_EQ(joints(a).size(), 5u);
  EXPECT_GT(members(a, "rebar").size(), 80u);  // 1.85 m of 20 mm discs
  EXPECT_GT(members(a, "tie").size(), 60u);
  for (std::size_t i : members(a, "knee")) EXPECT_LE(a.x[i] + a.z[i], 1.1 + 1e-9);  // inside the triangle
  EXPECT_LE(ms::max_overlap_ratio(a), 1e-9);

  spec.packing = ms::PackingSpec::random_sizes(0.015, 0.025);
  const Assembly b = ms::make_geometry(spec, 1);
  EXPECT_LE(ms::max_overlap_ratio(b), kMaxOverlap);
  EXPECT_GT(members(b, "tie").size(), 50u);

  spec.joints.push_back({"slab", "column", JointKind::bonded});
  EXPECT_THROW(ms::make_geometry(spec, 1), mdem::InputError);
}

TEST(Templates, SameSeedSameAssemblyOtherSeedOther) {
  ms::WallSpec spec;
  spec.width = 1.0;
  spec.height = 1.0;
  spec.packing = ms::PackingSpec::random_sizes(0.02, 0.03);
  const Assembly a = ms::make_wall(spec, 9), b = ms::make_wall(spec, 9), c = ms::make_wall(spec, 10);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.division, b.division);
  EXPECT_EQ(a.support, b.support);
  EXPECT_NE(a.radius, c.radius);
}

TEST(Templates, RejectBadSpecs) {
  ms::WallSpec wall;
  wall.width = -1.0;
  EXPECT_THROW(ms::make_wall(wall, 1), mdem::InputError);
  ms::RcPierSpec pier;
  pier.rebars.cover = 0.6;
  EXPECT_THROW(ms::make_rc_pier(pier, 1), mdem::InputError);
  pier = {};
  pier.rebars.count = 0;
  EXPECT_THROW(ms::make_rc_pier(pier, 1), mdem::InputError);
  ms::FrameSpec frame;
  frame.column_width = 2.0;
  EXPECT_THROW(ms::make_frame(frame, 1), mdem::InputError);
  ms::SpecimenSpec specimen;
  specimen.width = 0.004;  // narrower than one 10 mm disc
  EXPECT_THROW(ms::make_specimen(specimen, 1), mdem::InputError);
}

TEST(Block, MillionDiscsWithGroundOrPlatens) {
  const auto t0 = std::chrono::steady_clock::now();
  const Assembly a = ms::triangular_block(1000, 1000, 0.01);
  const double t = seconds_since(t0);
  EXPECT_EQ(a.size(), 1000u * 1001u);
  EXPECT_EQ(members(a, "block").size(), 1000000u);
  EXPECT_EQ(joints(a), (std::set<std::string>{"block|ground:bonded"}));
  RecordProperty("seconds", std::to_string(t));
  std::printf("triangular_block 1000 x 1000 + ground row: %.3f s\n", t);

  const Assembly p = ms::triangular_block(50, 40, 0.01, ms::BlockSupport::platens, 2);
  EXPECT_EQ(p.size(), 50u * 44u);
  EXPECT_EQ(names(p), (std::set<std::string>{"block", "platen"}));
  EXPECT_GT(group_of(p, "platen_bottom"), 0);
  EXPECT_GT(group_of(p, "platen_top"), 0);
  EXPECT_LE(ms::max_overlap_ratio(p), 1e-9);
}
