// Triangular and random dense packings of a region (paper §4(3), models 1 and 2).
#include "structures/packing.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>

#include "mdem/input_error.hpp"
#include "structures/cell_grid.hpp"

namespace mdem::structures {

// ---------------------------------------------------------------------------------------------
// Sizes

double SizeDistribution::smallest() const { return grading_diameter.empty() ? min_diameter : grading_diameter.front(); }
double SizeDistribution::largest() const { return grading_diameter.empty() ? max_diameter : grading_diameter.back(); }

double SizeDistribution::mean() const {
  if (grading_diameter.empty()) return 0.5 * (min_diameter + max_diameter);
  // Number density ∝ ΔP/ΔD · D^-2 per segment: ∫D·n / ∫n = ln(D2/D1) / (1/D1 − 1/D2).
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k + 1 < grading_diameter.size(); ++k) {
    const double d1 = grading_diameter[k], d2 = grading_diameter[k + 1];
    const double dp = grading_passing[k + 1] - grading_passing[k];
    if (dp <= 0.0) continue;
    if (d2 <= d1) {  // a vertical step: all of dp at d1
      num += dp / d1;
      den += dp / (d1 * d1);
      continue;
    }
    const double rate = dp / (d2 - d1);
    num += rate * std::log(d2 / d1);
    den += rate * (1.0 / d1 - 1.0 / d2);
  }
  return den > 0.0 ? num / den : grading_diameter.front();
}

void SizeDistribution::validate(const char* key) const {
  const std::string k = key;
  if (grading_diameter.empty() && grading_passing.empty()) {
    if (!(min_diameter > 0.0))
      throw InputError(k + ".min_diameter: expected a positive length, got " + std::to_string(min_diameter));
    if (!(max_diameter >= min_diameter))
      throw InputError(k + ".max_diameter: expected at least min_diameter (" + std::to_string(min_diameter) +
                       " m), got " + std::to_string(max_diameter));
    return;
  }
  if (grading_diameter.size() != grading_passing.size() || grading_diameter.size() < 2)
    throw InputError(k + ".grading: expected matching lists of at least two diameters and passing fractions");
  if (!(grading_diameter.front() > 0.0))
    throw InputError(k + ".grading: expected positive diameters");
  for (std::size_t i = 1; i < grading_diameter.size(); ++i) {
    if (grading_diameter[i] < grading_diameter[i - 1])
      throw InputError(k + ".grading: expected ascending diameters");
    if (grading_passing[i] < grading_passing[i - 1])
      throw InputError(k + ".grading: expected non-decreasing passing fractions");
  }
  if (grading_passing.front() != 0.0 || grading_passing.back() != 1.0)
    throw InputError(k + ".grading: expected passing fractions from 0 to 1, got " +
                     std::to_string(grading_passing.front()) + " to " + std::to_string(grading_passing.back()));
}

DiameterSampler::DiameterSampler(const SizeDistribution& sizes) : lo_(sizes.smallest()), hi_(sizes.largest()) {
  if (sizes.grading_diameter.empty()) return;
  double total = 0.0;
  d_.push_back(sizes.grading_diameter.front());
  cumulative_.push_back(0.0);
  for (std::size_t k = 0; k + 1 < sizes.grading_diameter.size(); ++k) {
    const double d1 = sizes.grading_diameter[k], d2 = sizes.grading_diameter[k + 1];
    const double dp = sizes.grading_passing[k + 1] - sizes.grading_passing[k];
    // Number in the segment ∝ ΔP/ΔD · (1/D1 − 1/D2) = ΔP/(D1·D2); a vertical step is ΔP/D1².
    total += dp > 0.0 ? dp / (d1 * d2) : 0.0;
    d_.push_back(d2);
    cumulative_.push_back(total);
  }
}

double DiameterSampler::operator()(Rng& rng) const {
  if (d_.empty()) return lo_ + (hi_ - lo_) * rng.uniform();
  const double u = rng.uniform() * cumulative_.back();
  std::size_t k = std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin();
  k = std::clamp<std::size_t>(k, 1, d_.size() - 1);
  while (k + 1 < d_.size() && cumulative_[k] <= cumulative_[k - 1]) ++k;  // skip empty segments
  const double d1 = d_[k - 1], d2 = d_[k];
  const double v = rng.uniform();
  if (d2 <= d1) return d1;
  return 1.0 / (1.0 / d1 - v * (1.0 / d1 - 1.0 / d2));
}

// ---------------------------------------------------------------------------------------------
// Filters

namespace {

bool is_box(const Region& region) {
  if (region.vertices.size() != 4) return false;
  const Rect b = region.bounds();
  for (const Point& p : region.vertices)
    if ((p.x != b.x0 && p.x != b.x1) || (p.z != b.z0 && p.z != b.z1)) return false;
  return true;
}

bool keeps(const Region& region, bool box, const Rect& bounds, Keep keep, double x, double z, double r) {
  const double tol = 1e-9 * r;
  if (box) {
    const double m = keep == Keep::whole ? r - tol : -tol;
    return bounds.inset(m).contains({x, z});
  }
  if (!region.contains({x, z}, tol)) return false;
  return keep == Keep::centre || region.boundary_distance({x, z}) >= r - tol;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Triangular lattice

Discs triangular(const Region& region, double diameter, Keep keep) {
  if (!(diameter > 0.0)) throw InputError("packing.diameter: expected a positive length, got " + std::to_string(diameter));
  if (region.vertices.size() < 3) throw InputError("region: expected at least three vertices");
  const Rect b = region.bounds();
  const double r = 0.5 * diameter;
  const double h = diameter * std::sqrt(3.0) / 2.0;
  const double tol = 1e-9 * diameter;
  const bool box = is_box(region);
  const long rows = static_cast<long>(std::floor((b.height() - r + tol) / h)) + 1;
  const long cols = static_cast<long>(std::floor((b.width() - r + tol) / diameter)) + 1;
  Discs out;
  if (rows <= 0 || cols <= 0) return out;
  out.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (long j = 0; j < rows; ++j) {
    const double z = b.z0 + r + static_cast<double>(j) * h;
    const double x0 = b.x0 + r + ((j & 1) ? r : 0.0);
    for (long i = 0; i < cols; ++i) {
      const double x = x0 + static_cast<double>(i) * diameter;
      if (keeps(region, box, b, keep, x, z, r)) out.add(x, z, r);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Random packing: lowest-pocket-first deposition on an advancing front

namespace {

constexpr int32_t kLeft = 0, kRight = 1, kFloor = 2, kFirstDisc = 3;

struct Pocket {
  double z;      // priority: height of the candidate centre [m]
  uint64_t seq;  // tie-break: first pushed, first served
  int32_t a, b;  // front members; valid while next[a] == b
  bool operator>(const Pocket& o) const { return z != o.z ? z > o.z : seq > o.seq; }
};

class Deposition {
 public:
  Deposition(const Rect& box, const SizeDistribution& sizes, uint64_t seed, const Discs& floor, const Discs& fixed)
      : box_(box), sample_(sizes), rng_(seed), rmax_(0.5 * sizes.largest()),
        // Pockets are ranked by where the smallest disc would sit: measured denser than the
        // mean (φ 0.818 vs 0.813, 5–10 mm) or ranking by each drawn disc (0.804).
        rref_(0.5 * sizes.smallest()) {
    double rseed = 0.0, zseed = box.z0;
    for (std::size_t i = 0; i < floor.size(); ++i) {
      rseed = std::max(rseed, floor.radius[i]);
      zseed = std::min(zseed, floor.z[i] - floor.radius[i]);
    }
    for (double r : fixed.radius) rseed = std::max(rseed, r);
    const double cell = 2.0 * std::max(rmax_, rseed);
    grid_ = CellGrid(box.x0 - cell, zseed - cell, box.x1 + cell, box.z1 + cell, cell);
    tol_ = 1e-9 * rmax_;
    for (int32_t i = 0; i < kFirstDisc; ++i) new_node(0.0, 0.0, 0.0);
    seeded_ = false;
    std::vector<int32_t> chain{kLeft};
    std::vector<std::size_t> order(floor.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return floor.x[p] < floor.x[q]; });
    for (std::size_t i : order) {
      const double x = floor.x[i], z = floor.z[i], r = floor.radius[i];
      if (x + r < grid_.x0() || x - r > grid_.x1()) continue;  // too far out to touch anything
      const int32_t n = new_node(x, z, r);
      grid_.insert(n, x, z);
      if (x + r > box.x0 && x - r < box.x1) chain.push_back(n);
    }
    if (chain.size() > 1) seeded_ = true;
    else chain.push_back(kFloor);
    chain.push_back(kRight);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      on_chain_[chain[i]] = 1;
      if (i > 0) prev_[chain[i]] = chain[i - 1];
      if (i + 1 < chain.size()) next_[chain[i]] = chain[i + 1];
    }
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      const int32_t n = new_node(fixed.x[i], fixed.z[i], fixed.radius[i]);
      grid_.insert(n, fixed.x[i], fixed.z[i]);
      pending_[n] = 1;
    }
    first_new_ = static_cast<int32_t>(x_.size());
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) push(chain[i]);
  }

  void run() {
    double r = 0.5 * sample_(rng_);
    while (!heap_.empty()) {
      const Pocket p = heap_.top();
      heap_.pop();
      const int32_t a = p.a, b = p.b;
      if (!on_chain_[a] || next_[a] != b || closed_to_[a] == b) continue;
      double rr = r, x = 0.0, z = 0.0;
      bool fitted = false;  // a disc sized to a wide gap, not drawn: keep r for the next one
      if (!candidate(a, b, rr, x, z)) {
        const double rf = fit_radius(a, b);
        if (!(rf <= rmax_) || !candidate(a, b, rf, x, z)) { close(a, b); continue; }
        rr = rf;
        fitted = true;
      }
      if (z + rr > box_.z1 + tol_) {  // under the ceiling: touch it and one of a, b instead
        if (ceiling_candidate(a, b, rr, x, z) && overlapping(x, z, rr) < 0) place(a, b, x, z, rr);
        else if (ceiling_candidate(b, a, rr, x, z) && overlapping(x, z, rr) < 0) place(a, b, x, z, rr);
        else { close(a, b); continue; }
        if (!fitted) r = 0.5 * sample_(rng_);
        continue;
      }
      const int32_t k = overlapping(x, z, rr);
      if (k < 0) {
        place(a, b, x, z, rr);
        if (!fitted) r = 0.5 * sample_(rng_);
        continue;
      }
      if (pending_[k]) {
        // A fixed disc (a rebar) the front has not reached yet: touch it from a or from b, or,
        // when there is no room for that, make it a front member between a and b.
        if ((candidate(a, k, rr, x, z) && fits(x, z, rr)) || (candidate(k, b, rr, x, z) && fits(x, z, rr))) {
          place(a, b, x, z, rr);
          if (!fitted) r = 0.5 * sample_(rng_);
        } else {
          pending_[k] = 0;
          on_chain_[k] = 1;
          link(a, k);
          link(k, b);
          push(a);
          push(k);
        }
        continue;
      }
      // The candidate hits front member k: the members between a (or b) and k are now buried,
      // and the pocket becomes (a, k) or (k, b) (Feng et al. 2003).
      const int side = side_of(a, b, k);
      if (side > 0) {
        for (int32_t n = b; n != k; n = next_[n]) on_chain_[n] = 0;
        link(a, k);
        push(a);
      } else if (side < 0) {
        for (int32_t n = a; n != k; n = prev_[n]) on_chain_[n] = 0;
        link(k, b);
        push(k);
      } else {
        close(a, b);
      }
    }
  }

  Discs result() const {
    Discs out;
    out.reserve(x_.size() - first_new_);
    for (std::size_t i = first_new_; i < x_.size(); ++i) out.add(x_[i], z_[i], r_[i]);
    return out;
  }

 private:
  int32_t new_node(double x, double z, double r) {
    x_.push_back(x); z_.push_back(z); r_.push_back(r);
    next_.push_back(-1); prev_.push_back(-1); on_chain_.push_back(0); pending_.push_back(0); closed_to_.push_back(-1);
    return static_cast<int32_t>(x_.size() - 1);
  }
  void link(int32_t a, int32_t b) { next_[a] = b; prev_[b] = a; }
  void close(int32_t a, int32_t b) { closed_to_[a] = b; }

  // Centre of a disc of radius r tangent to front members a and b, on the outer side of the
  // front (left of a→b). False when they are too far apart for it to touch both.
  bool candidate(int32_t a, int32_t b, double r, double& x, double& z) const {
    if (a >= kFirstDisc && b >= kFirstDisc) {
      const double dx = x_[b] - x_[a], dz = z_[b] - z_[a];
      const double d = std::hypot(dx, dz);
      const double la = r_[a] + r, lb = r_[b] + r;
      if (d > la + lb || d <= 0.0) return false;
      const double along = (la * la - lb * lb + d * d) / (2.0 * d);
      const double perp = std::sqrt(std::max(0.0, la * la - along * along));
      const double ux = dx / d, uz = dz / d;
      x = x_[a] + along * ux - perp * uz;
      z = z_[a] + along * uz + perp * ux;
      return true;
    }
    if (a == kLeft && b >= kFirstDisc) return wall_tangent(b, box_.x0 + r, r, x, z);
    if (a >= kFirstDisc && b == kRight) return wall_tangent(a, box_.x1 - r, r, x, z);
    if (a == kFloor && b >= kFirstDisc) return floor_tangent(b, -1.0, r, x, z);
    if (a >= kFirstDisc && b == kFloor) return floor_tangent(a, +1.0, r, x, z);
    if (a == kLeft && b == kFloor) { x = box_.x0 + r; z = box_.z0 + r; return true; }
    if (a == kFloor && b == kRight) { x = box_.x1 - r; z = box_.z0 + r; return true; }
    return false;
  }
  bool wall_tangent(int32_t n, double xc, double r, double& x, double& z) const {
    const double q = (r + r_[n]) * (r + r_[n]) - (xc - x_[n]) * (xc - x_[n]);
    if (q < 0.0) return false;
    x = xc;
    z = z_[n] + std::sqrt(q);
    return true;
  }
  bool floor_tangent(int32_t n, double side, double r, double& x, double& z) const {
    const double zc = box_.z0 + r;
    const double q = (r + r_[n]) * (r + r_[n]) - (zc - z_[n]) * (zc - z_[n]);
    if (q < 0.0) return false;
    x = x_[n] + side * std::sqrt(q);
    z = zc;
    return true;
  }
  // Smallest radius that touches both a and b when the gap between them is wide [m].
  double fit_radius(int32_t a, int32_t b) const {
    double gap = -1.0;
    if (a >= kFirstDisc && b >= kFirstDisc) gap = std::hypot(x_[b] - x_[a], z_[b] - z_[a]) - r_[a] - r_[b];
    else if (a == kLeft && b >= kFirstDisc) gap = x_[b] - r_[b] - box_.x0;
    else if (a >= kFirstDisc && b == kRight) gap = box_.x1 - x_[a] - r_[a];
    else if (a == kFloor && b >= kFirstDisc) gap = z_[b] - r_[b] - box_.z0;
    else if (a >= kFirstDisc && b == kFloor) gap = z_[a] - r_[a] - box_.z0;
    return gap > 0.0 ? 0.5 * gap * (1.0 + 1e-12) : -1.0;
  }
  // Disc of radius r touching the ceiling and member a, on the side of member b.
  bool ceiling_candidate(int32_t a, int32_t b, double r, double& x, double& z) const {
    z = box_.z1 - r;
    if (a == kLeft) { x = box_.x0 + r; return true; }
    if (a == kRight) { x = box_.x1 - r; return true; }
    if (a < kFirstDisc) return false;
    const double q = (r + r_[a]) * (r + r_[a]) - (z - z_[a]) * (z - z_[a]);
    if (q < 0.0) return false;
    double toward = 0.0;
    if (b == kRight) toward = 1.0;
    else if (b == kLeft) toward = -1.0;
    else if (b == kFloor) toward = next_[a] == kFloor ? 1.0 : -1.0;
    else toward = x_[b] >= x_[a] ? 1.0 : -1.0;
    x = x_[a] + toward * std::sqrt(q);
    return true;
  }

  // The member the disc (x, z, r) overlaps most (a disc, a side or the floor), or −1.
  int32_t overlapping(double x, double z, double r) const {
    int32_t worst = -1;
    double deepest = tol_;
    if (box_.x0 - (x - r) > deepest) { deepest = box_.x0 - (x - r); worst = kLeft; }
    if ((x + r) - box_.x1 > deepest) { deepest = (x + r) - box_.x1; worst = kRight; }
    if (!seeded_ && box_.z0 - (z - r) > deepest) { deepest = box_.z0 - (z - r); worst = kFloor; }
    grid_.for_each_near(x, z, [&](int32_t j) {
      const double dx = x_[j] - x, dz = z_[j] - z;
      const double reach = r + r_[j];
      if (dx * dx + dz * dz >= reach * reach) return;
      const double depth = reach - std::sqrt(dx * dx + dz * dz);
      if (depth > deepest) { deepest = depth; worst = j; }
    });
    return worst;
  }

  bool fits(double x, double z, double r) const { return z + r <= box_.z1 + tol_ && overlapping(x, z, r) < 0; }

  // +1 when k follows b on the front, −1 when it precedes a, 0 when not found nearby.
  int side_of(int32_t a, int32_t b, int32_t k) const {
    if (k == a || k == b) return 0;
    if (k == kLeft) return -1;
    if (k == kRight) return +1;
    if (!on_chain_[k]) return 0;
    int32_t p = a, q = b;
    for (int step = 0; step < 4096 && (p != kLeft || q != kRight); ++step) {
      if (p != kLeft) { p = prev_[p]; if (p == k) return -1; }
      if (q != kRight) { q = next_[q]; if (q == k) return +1; }
    }
    return 0;
  }

  void place(int32_t a, int32_t b, double x, double z, double r) {
    const int32_t n = new_node(x, z, r);
    grid_.insert(n, x, z);
    on_chain_[n] = 1;
    link(a, n);
    link(n, b);
    push(a);
    push(n);
  }

  void push(int32_t a) {
    const int32_t b = next_[a];
    double x = 0.0, z = 0.0, r = rref_;
    if (!candidate(a, b, r, x, z)) {
      r = fit_radius(a, b);
      if (!(r <= rmax_) || !candidate(a, b, r, x, z)) { close(a, b); return; }
    }
    heap_.push({std::min(z, box_.z1 - r), seq_++, a, b});
  }

  Rect box_;
  DiameterSampler sample_;
  Rng rng_;
  double rmax_, rref_, tol_ = 0.0;
  bool seeded_ = false;
  CellGrid grid_;
  std::vector<double> x_, z_, r_;
  std::vector<int32_t> next_, prev_, closed_to_;
  std::vector<uint8_t> on_chain_, pending_;  // on the front; fixed disc not reached yet
  int32_t first_new_ = 0;
  uint64_t seq_ = 0;
  std::priority_queue<Pocket, std::vector<Pocket>, std::greater<Pocket>> heap_;
};

}  // namespace

Discs random(const Region& region, const SizeDistribution& sizes, uint64_t seed, Keep keep, const Discs& floor,
             const Discs& fixed) {
  sizes.validate("packing");
  if (region.vertices.size() < 3) throw InputError("region: expected at least three vertices");
  const Rect b = region.bounds();
  if (!(b.width() >= sizes.largest()) || !(b.height() >= sizes.largest()))
    throw InputError("packing.max_diameter: region " + std::to_string(b.width()) + " m × " +
                     std::to_string(b.height()) + " m is smaller than one disc of " +
                     std::to_string(sizes.largest()) + " m");
  Deposition fill(b, sizes, seed, floor, fixed);
  fill.run();
  Discs all = fill.result();
  const bool box = is_box(region);
  if (box && keep == Keep::centre && floor.size() == 0) return all;
  Discs out;
  out.reserve(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    // On a floor of discs the lowest discs may dip under the box bottom, which is then no cut.
    const double zmin = floor.size() == 0 ? -INFINITY : b.z0 + (keep == Keep::whole ? all.radius[i] : 0.0);
    if (keeps(region, box, b, keep, all.x[i], std::max(all.z[i], zmin), all.radius[i]))
      out.add(all.x[i], all.z[i], all.radius[i]);
  }
  return out;
}

}  // namespace mdem::structures
