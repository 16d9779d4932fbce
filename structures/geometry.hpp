// Plane regions that packings fill and templates cut into divisions (paper §2(1): the model
// is divided by element coordinates). x horizontal, z vertical, metres.
#pragma once
#include <vector>

namespace mdem::structures {

struct Point {
  double x = 0.0, z = 0.0;  // [m]
};

// Axis-aligned box [x0, x1] × [z0, z1] [m]; also the window of packing measurements.
struct Rect {
  double x0 = 0.0, z0 = 0.0, x1 = 0.0, z1 = 0.0;
  double width() const { return x1 - x0; }
  double height() const { return z1 - z0; }
  bool contains(Point p, double tol = 0.0) const {
    return p.x >= x0 - tol && p.x <= x1 + tol && p.z >= z0 - tol && p.z <= z1 + tol;
  }
  // The box shrunk by m on every side (grown when m < 0).
  Rect inset(double m) const { return {x0 + m, z0 + m, x1 - m, z1 - m}; }
};

// A simple polygon (either orientation, not self-intersecting, last vertex not repeated).
// Rectangles are polygons too; Region::rectangle builds one.
struct Region {
  std::vector<Point> vertices;

  static Region rectangle(double x0, double z0, double x1, double z1) {
    return Region{{{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}}};
  }
  static Region rectangle(const Rect& r) { return rectangle(r.x0, r.z0, r.x1, r.z1); }

  Rect bounds() const;
  double area() const;  // [m²], positive for either orientation
  // Inside, or within tol [m] of the boundary (so points on a shared edge belong to both).
  bool contains(Point p, double tol = 0.0) const;
  // Distance from p to the nearest edge [m], whether p is inside or not.
  double boundary_distance(Point p) const;
};

// Distance from p to the segment a–b [m].
double segment_distance(Point p, Point a, Point b);

}  // namespace mdem::structures
