// Packing fraction and overlap of a packing (the acceptance checks of docs/structures.md).
#include "structures/measure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "structures/cell_grid.hpp"

namespace mdem::structures {

namespace {

// Area of the disc (cx, cz, r) inside the window. Substituting x = cx + r·sin θ removes the
// square-root ends of the chord length; the clipped chord is then piecewise smooth and the
// midpoint rule with 512 points is good to about 1e-6 of the disc area.
double clipped_area(double cx, double cz, double r, const Rect& w) {
  if (cx - r >= w.x0 && cx + r <= w.x1 && cz - r >= w.z0 && cz + r <= w.z1) return std::numbers::pi * r * r;
  if (cx + r <= w.x0 || cx - r >= w.x1 || cz + r <= w.z0 || cz - r >= w.z1) return 0.0;
  const double ta = std::asin(std::clamp((w.x0 - cx) / r, -1.0, 1.0));
  const double tb = std::asin(std::clamp((w.x1 - cx) / r, -1.0, 1.0));
  constexpr int n = 512;
  const double dt = (tb - ta) / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double c = std::cos(ta + (k + 0.5) * dt);
    const double len = std::min(w.z1, cz + r * c) - std::max(w.z0, cz - r * c);
    if (len > 0.0) sum += len * r * c;
  }
  return sum * dt;
}

}  // namespace

double packing_fraction(std::span<const double> x, std::span<const double> z, std::span<const double> radius,
                        const Rect& window) {
  const double area = window.width() * window.height();
  if (!(area > 0.0)) return 0.0;
  double covered = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) covered += clipped_area(x[i], z[i], radius[i], window);
  return covered / area;
}

double max_overlap_ratio(std::span<const double> x, std::span<const double> z, std::span<const double> radius) {
  const std::size_t n = x.size();
  if (n < 2) return 0.0;
  double x0 = x[0], x1 = x[0], z0 = z[0], z1 = z[0], rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x0 = std::min(x0, x[i]); x1 = std::max(x1, x[i]);
    z0 = std::min(z0, z[i]); z1 = std::max(z1, z[i]);
    rmax = std::max(rmax, radius[i]);
  }
  CellGrid grid(x0, z0, x1, z1, std::max(2.0 * rmax, 1e-12));
  for (std::size_t i = 0; i < n; ++i) grid.insert(static_cast<int32_t>(i), x[i], z[i]);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    grid.for_each_near(x[i], z[i], [&](int32_t j) {
      if (static_cast<std::size_t>(j) <= i) return;
      const double reach = radius[i] + radius[j];
      const double dx = x[j] - x[i], dz = z[j] - z[i];
      if (dx * dx + dz * dz >= reach * reach) return;
      const double depth = reach - std::sqrt(dx * dx + dz * dz);
      worst = std::max(worst, depth / std::min(radius[i], radius[j]));
    });
  }
  return worst;
}

}  // namespace mdem::structures
