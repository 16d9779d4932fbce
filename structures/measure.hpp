// Checks on a packing: packing fraction over a window and the deepest overlap. Used by the
// tests and by callers that want to report what a packing achieved.
#pragma once
#include <span>

#include "solver/assembly.hpp"
#include "structures/geometry.hpp"
#include "structures/packing.hpp"

namespace mdem::structures {

// Disc area inside the window / window area; discs crossing the window edge count with
// their clipped area (computed by quadrature, error < 1e-6 of a disc).
double packing_fraction(std::span<const double> x, std::span<const double> z, std::span<const double> radius,
                        const Rect& window);
inline double packing_fraction(const Discs& d, const Rect& window) { return packing_fraction(d.x, d.z, d.radius, window); }
inline double packing_fraction(const solver::Assembly& a, const Rect& window) {
  return packing_fraction(a.x, a.z, a.radius, window);
}

// max over pairs of (r_i + r_j − D_ij) / min(r_i, r_j); 0 when no two discs overlap.
double max_overlap_ratio(std::span<const double> x, std::span<const double> z, std::span<const double> radius);
inline double max_overlap_ratio(const Discs& d) { return max_overlap_ratio(d.x, d.z, d.radius); }
inline double max_overlap_ratio(const solver::Assembly& a) { return max_overlap_ratio(a.x, a.z, a.radius); }

}  // namespace mdem::structures
