// Point-in-polygon and edge distances for regions (paper §2(1)).
#include "structures/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mdem::structures {

Rect Region::bounds() const {
  Rect r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Point& p : vertices) {
    r.x0 = std::min(r.x0, p.x);
    r.z0 = std::min(r.z0, p.z);
    r.x1 = std::max(r.x1, p.x);
    r.z1 = std::max(r.z1, p.z);
  }
  return r;
}

double Region::area() const {
  double a = 0.0;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    a += vertices[j].x * vertices[i].z - vertices[i].x * vertices[j].z;
  return std::abs(a) / 2.0;
}

double segment_distance(Point p, Point a, Point b) {
  const double ux = b.x - a.x, uz = b.z - a.z;
  const double len2 = ux * ux + uz * uz;
  double s = len2 > 0.0 ? ((p.x - a.x) * ux + (p.z - a.z) * uz) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(p.x - (a.x + s * ux), p.z - (a.z + s * uz));
}

double Region::boundary_distance(Point p) const {
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) d = std::min(d, segment_distance(p, vertices[j], vertices[i]));
  return d;
}

bool Region::contains(Point p, double tol) const {
  const std::size_t n = vertices.size();
  if (n < 3) return false;
  // Crossing number; the half-open rule (zi > p.z) != (zj > p.z) counts each edge once.
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = vertices[i];
    const Point& b = vertices[j];
    if ((a.z > p.z) != (b.z > p.z)) {
      const double xc = a.x + (p.z - a.z) * (b.x - a.x) / (b.z - a.z);
      if (p.x < xc) inside = !inside;
    }
  }
  if (inside || tol <= 0.0) return inside;
  return boundary_distance(p) <= tol;
}

}  // namespace mdem::structures
