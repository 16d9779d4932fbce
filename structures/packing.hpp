// Disc packings of a region: the equilateral triangular lattice (paper Fig. 6, model 1) and a
// dense random packing of graded discs (paper Fig. 7, model 2). Pure functions of their input
// and seed; no time, no loads, no materials.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "structures/geometry.hpp"
#include "structures/rng.hpp"

namespace mdem::structures {

// Discs without divisions, structure-of-arrays like solver::Assembly. Centre [m], radius [m].
struct Discs {
  std::vector<double> x, z, radius;
  std::size_t size() const { return x.size(); }
  void reserve(std::size_t n) { x.reserve(n); z.reserve(n); radius.reserve(n); }
  void add(double xi, double zi, double ri) { x.push_back(xi); z.push_back(zi); radius.push_back(ri); }
};

// Which discs of a fill a region keeps: those whose centre is inside (paper §2(1): division
// by element coordinates), or only those lying wholly inside.
enum class Keep : uint8_t { centre, whole };

// Gravel sizes. Without a grading, diameters are uniform by number in [min, max]. With one,
// grading_diameter (ascending) and grading_passing (fraction passing by mass, which is area
// in 2D, non-decreasing, first 0 and last 1) define a sieve curve, linear between points, and
// its first and last diameters are the range (min/max_diameter are then not used).
struct SizeDistribution {
  double min_diameter = 0.005;  // [m]
  double max_diameter = 0.010;  // [m]
  std::vector<double> grading_diameter;  // [m]
  std::vector<double> grading_passing;   // [-]

  static SizeDistribution uniform(double dmin, double dmax) { return {dmin, dmax, {}, {}}; }
  double smallest() const;  // [m] the range actually used
  double largest() const;   // [m]
  double mean() const;      // [m] number-mean diameter
  void validate(const char* key) const;  // throws InputError naming key
};

// Draws diameters [m] from a distribution by its inverse CDF (portable: see rng.hpp).
// A sieve curve by mass becomes a number density ∝ (mass density)/D² in 2D, so within a
// segment 1/D is uniform: 1/D = 1/D_k − u·(1/D_k − 1/D_k+1).
class DiameterSampler {
 public:
  explicit DiameterSampler(const SizeDistribution& sizes);
  double operator()(Rng& rng) const;

 private:
  double lo_ = 0.0, hi_ = 0.0;
  std::vector<double> d_, cumulative_;  // segment ends, cumulative number weight
};

// Triangular lattice of touching equal discs of diameter d [m]: rows horizontal, spacing d
// along a row and d·√3/2 between rows, odd rows shifted by d/2. The lattice is anchored to
// the region's bounding box: row 0 touches its bottom, the first disc of an even row its left
// side. Packing fraction π/(2√3) ≈ 0.9069.
Discs triangular(const Region& region, double diameter, Keep keep = Keep::centre);

// Dense random packing of the region's bounding box, then filtered by `keep`.
//
// Design note: constructive "lowest pocket first" deposition (Feng, Han & Owen 2003, advancing
// front, here a front running from the left side to the right side of the box). Every new disc
// is tangent to two front members (discs, the box sides, the floor or the ceiling), so no two
// discs overlap (to round-off) and no relaxation is needed; lowest-first keeps the front flat
// and the packing dense (measured φ ≈ 0.817 for 5–10 mm, 0.806 for 1–20 mm, 0.907 for equal
// discs, which crystallise). The box sides, bottom and top are flat faces of the packing,
// like formwork. A cell grid of side d_max keeps it O(N): 10^5 discs in about 0.1 s.
//
// `floor`: optional discs (e.g. the top row of ground or platen discs, touching) the packing
// is deposited on instead of the box bottom. `fixed`: optional discs inside the box (rebars)
// the packing grows around: when the front reaches one, the next disc is placed touching it,
// or, if there is no room, it joins the front. Neither is part of the output.
Discs random(const Region& region, const SizeDistribution& sizes, uint64_t seed, Keep keep = Keep::centre,
             const Discs& floor = {}, const Discs& fixed = {});

}  // namespace mdem::structures
