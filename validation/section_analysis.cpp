// Plane-section analysis of a rectangular RC section: EC2 stress blocks, bilinear steel, axial
// equilibrium by bisection, M_n as the peak of the moment–curvature curve (EN 1992-1-1 §3.1.7, §6.1).
#include "validation/section_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mdem::validation {

namespace {

// EC2 §3.1.7(3), eq. 3.19–3.20 for f_ck ≤ 50 MPa: the block's depth factor and strength factor.
constexpr double kLambda = 0.8;
constexpr double kEta = 1.0;

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check(const SteelGrade& s) {
  if (!(s.E > 0) || !(s.fy > 0)) throw std::invalid_argument("SteelGrade: E and fy must be positive");
  if (!(s.fu_over_fy >= 1)) throw std::invalid_argument("SteelGrade: fu_over_fy must be at least 1, got " + str(s.fu_over_fy));
  if (!(s.eps_u > s.fy / s.E))
    throw std::invalid_argument("SteelGrade: eps_u = " + str(s.eps_u) + " must exceed the yield strain fy/E = " + str(s.fy / s.E));
}

void check(const Concrete& c) {
  if (!(c.fc > 0)) throw std::invalid_argument("Concrete: fc must be positive, got " + str(c.fc));
  if (!(c.eps_c2 > 0) || !(c.eps_cu2 >= c.eps_c2))
    throw std::invalid_argument("Concrete: need 0 < eps_c2 <= eps_cu2, got " + str(c.eps_c2) + " and " + str(c.eps_cu2));
  if (!(c.n > 0)) throw std::invalid_argument("Concrete: the exponent n must be positive, got " + str(c.n));
}

void check(const RectSection& s) {
  if (!(s.depth > 0) || !(s.width > 0)) throw std::invalid_argument("RectSection: depth and width must be positive");
  // No bars: with no tensile strength the section could not carry a moment at N = 0.
  if (s.bars.empty()) throw std::invalid_argument("RectSection: no bar layers");
  for (const BarLayer& b : s.bars) {
    if (!(b.depth >= 0 && b.depth <= s.depth))
      throw std::invalid_argument("RectSection: a bar layer at depth " + str(b.depth) + " m lies outside the section (h = " +
                                  str(s.depth) + " m)");
    if (!(b.area > 0)) throw std::invalid_argument("RectSection: a bar layer's area must be positive, got " + str(b.area));
  }
}

void check_all(const RectSection& section, const Concrete& concrete, const SteelGrade& steel, double N) {
  check(section);
  check(concrete);
  check(steel);
  if (!(N >= 0) || !std::isfinite(N))
    throw std::invalid_argument("the axial load N must be a compression (N >= 0), got " + str(N));
}

double deepest_bar(const RectSection& s) {
  double d = 0;
  for (const BarLayer& b : s.bars) d = std::max(d, b.depth);
  return d;
}

// 8-point Gauss–Legendre on [−1, 1]: exact for polynomials up to degree 15.
constexpr std::array<double, 4> kGaussNode = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                              0.9602898564975363};
constexpr std::array<double, 4> kGaussWeight = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                                0.1012285362903763};

// The section's axial force and moment about mid-depth at (top strain, curvature).
struct Resultants {
  double axial, moment;
};

Resultants resultants(const RectSection& s, const Concrete& c, const SteelGrade& st, double top_strain, double curvature) {
  const ConcreteForce cf = concrete_force(c, s.width, s.depth, top_strain, curvature);
  const double half = 0.5 * s.depth;
  Resultants r{cf.force, cf.force * (half - cf.centroid_depth)};
  // Bars carry their steel stress over their whole area. The concrete they displace in the
  // compression zone is deliberately not subtracted (it would take A_s·σ_c off the compression, a
  // slight rise of the neutral axis); the checks this analysis serves do not need that refinement.
  for (const BarLayer& b : s.bars) {
    const double f = b.area * st.stress(top_strain - curvature * b.depth);
    r.axial += f;
    r.moment += f * (half - b.depth);
  }
  return r;
}

// The axial force at uniform strain (φ = 0).
double uniform_axial(const RectSection& s, const Concrete& c, const SteelGrade& st, double strain) {
  return resultants(s, c, st, strain, 0.0).axial;
}

// The largest curvature at a top strain before the deepest bar ruptures: it is then at −eps_u.
// On [0, this] no bar is ruptured, so the axial force is continuous and non-increasing in φ.
double rupture_curvature(const RectSection& s, const SteelGrade& st, double top_strain) {
  return (top_strain + st.eps_u) / deepest_bar(s);
}

SectionPoint make_point(const RectSection& s, const Concrete& c, const SteelGrade& st, double top_strain, double curvature) {
  const Resultants r = resultants(s, c, st, top_strain, curvature);
  double tension = -std::numeric_limits<double>::infinity();
  for (const BarLayer& b : s.bars) tension = std::max(tension, curvature * b.depth - top_strain);
  const double x = curvature > 0 ? top_strain / curvature : std::numeric_limits<double>::infinity();
  return SectionPoint{curvature, x, r.moment, r.axial, top_strain, tension};
}

// The curvature at which the axial force equals N, knowing N(0) ≥ N ≥ N(φ_hi): bisection to the
// last representable bracket (far below the 1e-9 asked for; ~60 halvings, each cheap).
double solve_curvature(const RectSection& s, const Concrete& c, const SteelGrade& st, double N, double top_strain,
                       double phi_hi) {
  double lo = 0, hi = phi_hi;
  if (resultants(s, c, st, top_strain, 0.0).axial == N) return 0.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (resultants(s, c, st, top_strain, mid).axial >= N)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

// The range of top strains over which the curve exists: from the uniform strain that carries N
// to eps_cu2 or the top strain at which equilibrium first needs the deepest bar at eps_u.
struct StrainRange {
  double first, last;
};

StrainRange curve_range(const RectSection& s, const Concrete& c, const SteelGrade& st, double N) {
  const double squash = uniform_axial(s, c, st, c.eps_cu2);
  if (N > squash)
    throw std::invalid_argument("N = " + str(N) + " N exceeds the section's squash load " + str(squash) +
                                " N (uniform strain eps_cu2)");
  // The uniform axial force grows with the strain (both laws are non-decreasing up to eps_cu2 <
  // eps_u), so bisection finds the smallest top strain that carries N; keep the end that does.
  double first = 0;
  if (N > 0) {
    double lo = 0, hi = c.eps_cu2;
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      if (uniform_axial(s, c, st, mid) >= N)
        hi = mid;
      else
        lo = mid;
    }
    first = hi;
  }
  // At the rupture curvature the strain profile pivots about the deepest bar at −eps_u, so its
  // axial force grows with the top strain: past the top strain where it reaches N, equilibrium
  // needs more tension than an intact bar gives. Keep the end that does not.
  const auto excess = [&](double top) { return resultants(s, c, st, top, rupture_curvature(s, st, top)).axial - N; };
  if (excess(c.eps_cu2) <= 0) return {first, c.eps_cu2};
  if (excess(first) > 0)
    throw std::domain_error("the deepest bar ruptures before the section carries N = " + str(N) + " N");
  double lo = first, hi = c.eps_cu2;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (excess(mid) <= 0)
      lo = mid;
    else
      hi = mid;
  }
  return {first, lo};
}

SectionPoint point_at(const RectSection& s, const Concrete& c, const SteelGrade& st, double N, double top_strain) {
  const double phi_hi = rupture_curvature(s, st, top_strain);
  if (resultants(s, c, st, top_strain, 0.0).axial < N)
    throw std::domain_error("at top strain " + str(top_strain) + " the section carries less than N = " + str(N) +
                            " N even uncurved");
  if (resultants(s, c, st, top_strain, phi_hi).axial > N)
    throw std::domain_error("at top strain " + str(top_strain) + " equilibrium with N = " + str(N) +
                            " N needs a bar beyond its rupture strain");
  return make_point(s, c, st, top_strain, solve_curvature(s, c, st, N, top_strain, phi_hi));
}

}  // namespace

double SteelGrade::stress(double strain) const {
  const double a = std::abs(strain);
  const double eps_y = fy / E;
  if (a > eps_u) return 0.0;
  const double magnitude = a <= eps_y ? E * a : fy + (fu_over_fy - 1) * fy * (a - eps_y) / (eps_u - eps_y);
  return std::copysign(magnitude, strain);
}

double Concrete::stress(double strain) const {
  if (strain <= 0) return 0.0;
  switch (block) {
    case ConcreteBlock::parabola_rectangle:
      return strain < eps_c2 ? fc * (1 - std::pow(1 - strain / eps_c2, n)) : fc;  // eq. 3.17, 3.18
    case ConcreteBlock::rectangular:
      return strain >= (1 - kLambda) * eps_cu2 ? kEta * fc : 0.0;  // §3.1.7(3), Fig. 3.5
  }
  return 0.0;
}

// Design note: the closed-form integrals of eq. 3.17 in terms of strain carry a 1/φ² that cancels
// catastrophically as φ → 0 (nearly uniform strain, where the curve starts under axial load).
// Instead the depth is cut at the law's kinks (the neutral axis, ε_c2, or the block's edge) and each
// piece is integrated in y by 8-point Gauss–Legendre. On each piece σ(y) is a polynomial of degree n
// (2 for f_ck ≤ 50 MPa) or a constant, so σ and σ·y are integrated exactly: the closed form without
// its cancellation. A non-integer n (f_ck > 50) would be integrated to high, not exact, accuracy.
ConcreteForce concrete_force(const Concrete& c, double width, double depth, double top_strain, double curvature) {
  if (!(curvature >= 0)) throw std::invalid_argument("concrete_force: the curvature must be >= 0, got " + str(curvature));
  if (curvature == 0) {
    const double f = width * depth * c.stress(top_strain);
    return {f, f > 0 ? 0.5 * depth : 0.0};
  }
  const double kink = c.block == ConcreteBlock::parabola_rectangle ? c.eps_c2 : (1 - kLambda) * c.eps_cu2;
  const auto depth_at = [&](double strain) { return std::clamp((top_strain - strain) / curvature, 0.0, depth); };
  const std::array<double, 4> cuts = {0.0, depth_at(kink), depth_at(0.0), depth};
  double force = 0, first_moment = 0;  // per unit width, about the compressed face
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    const double a = cuts[p], b = cuts[p + 1];
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (std::size_t k = 0; k < kGaussNode.size(); ++k) {
      for (const double y : {mid - half * kGaussNode[k], mid + half * kGaussNode[k]}) {
        const double sigma = c.stress(top_strain - curvature * y);
        force += half * kGaussWeight[k] * sigma;
        first_moment += half * kGaussWeight[k] * sigma * y;
      }
    }
  }
  return {width * force, force > 0 ? first_moment / force : 0.0};
}

SectionPoint section_at_top_strain(const RectSection& section, const Concrete& concrete, const SteelGrade& steel,
                                   double N, double top_strain) {
  check_all(section, concrete, steel, N);
  if (!(top_strain >= 0 && top_strain <= concrete.eps_cu2))
    throw std::invalid_argument("top_strain = " + str(top_strain) + " lies outside [0, eps_cu2 = " + str(concrete.eps_cu2) + "]");
  return point_at(section, concrete, steel, N, top_strain);
}

SectionPoint nominal_strength(const RectSection& section, const Concrete& concrete, const SteelGrade& steel, double N) {
  check_all(section, concrete, steel, N);
  const StrainRange range = curve_range(section, concrete, steel, N);
  // Sample the curve, then refine around the best sample by golden-section search. The peak is
  // either inside (then the moment is unimodal over the two intervals beside the best sample at
  // this spacing) or at the limit.
  constexpr int kSamples = 400;
  const auto top_at = [&](int k) { return range.first + (range.last - range.first) * k / (kSamples - 1); };
  SectionPoint best = point_at(section, concrete, steel, N, range.first);
  int best_k = 0;
  for (int k = 1; k < kSamples; ++k) {
    const SectionPoint p = point_at(section, concrete, steel, N, top_at(k));
    if (p.moment > best.moment) {
      best = p;
      best_k = k;
    }
  }
  double lo = top_at(std::max(best_k - 1, 0)), hi = top_at(std::min(best_k + 1, kSamples - 1));
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  SectionPoint p1 = point_at(section, concrete, steel, N, x1), p2 = point_at(section, concrete, steel, N, x2);
  for (int k = 0; k < 100 && hi - lo > 1e-15 * range.last; ++k) {
    if (p1.moment >= p2.moment) {
      hi = x2;
      x2 = x1;
      p2 = p1;
      x1 = hi - g * (hi - lo);
      p1 = point_at(section, concrete, steel, N, x1);
    } else {
      lo = x1;
      x1 = x2;
      p1 = p2;
      x2 = lo + g * (hi - lo);
      p2 = point_at(section, concrete, steel, N, x2);
    }
  }
  for (const SectionPoint& p : {p1, p2})
    if (p.moment > best.moment) best = p;
  return best;
}

std::vector<SectionPoint> moment_curvature(const RectSection& section, const Concrete& concrete, const SteelGrade& steel,
                                           double N, int points) {
  check_all(section, concrete, steel, N);
  if (points < 2) throw std::invalid_argument("moment_curvature: need at least 2 points, got " + std::to_string(points));
  const StrainRange range = curve_range(section, concrete, steel, N);
  std::vector<SectionPoint> curve;
  curve.reserve(std::size_t(points));
  for (int k = 0; k < points; ++k) {
    const double top = k + 1 == points ? range.last : range.first + (range.last - range.first) * k / (points - 1);
    curve.push_back(point_at(section, concrete, steel, N, top));
  }
  return curve;
}

}  // namespace mdem::validation
