// Structure templates (paper §4, Figs. 4–10) and user geometry, all built by one engine:
// one packing over the members' bounding box, divisions by disc centre (paper §2(1)),
// rebars, supports and joints.
#include "structures/templates.hpp"

#include <algorithm>
#include <queue>
#include <cmath>
#include <string>
#include <utility>

#include "mdem/input_error.hpp"
#include "structures/cell_grid.hpp"

namespace mdem::structures {

namespace {



constexpr double kRowPitch = 0.86602540378443864676;  // √3/2: row spacing of the lattice per d
// Largest model a template builds (≈ 20 GB of solver state); more is a typo, refused before building.
constexpr double kMaxDiscs = 3e7;

std::string num(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

void require_positive(double v, const std::string& key) {
  if (!(v > 0.0)) throw InputError(key + ": expected a positive length, got " + num(v));
}

enum class Supports : uint8_t { none, ground, platens };

// What every template reduces to.
struct Plan {
  std::vector<Shape> shapes;
  std::vector<RebarLine> rebars;
  std::vector<JointRule> joints;
  PackingSpec packing;
  Supports supports = Supports::none;
  GroundSpec ground;
  int platen_rows = 0;
  double platen_diameter = 0.0;
  double thickness = 1.0;
};

// Rows of touching discs of diameter d, stacked as a triangular lattice: row k = 0..rows−1
// at z_first + dir·k·h, centres x = x_anchor + (odd(k + parity0) ? d/2 : 0) + i·d in [xlo, xhi].
void add_rows(Discs& out, double x_anchor, double z_first, int dir, int rows, int parity0, double d, double xlo,
              double xhi) {
  const double r = 0.5 * d, h = d * kRowPitch, tol = 1e-9 * d;
  for (int k = 0; k < rows; ++k) {
    const double z = z_first + dir * k * h;
    const double off = ((k + parity0) & 1) ? r : 0.0;
    const long i0 = static_cast<long>(std::ceil((xlo - x_anchor - off - tol) / d));
    const long i1 = static_cast<long>(std::floor((xhi - x_anchor - off + tol) / d));
    for (long i = i0; i <= i1; ++i) out.add(x_anchor + off + static_cast<double>(i) * d, z, r);
  }
}

// The first shape holding the point, or −1.
int shape_at(const std::vector<Shape>& shapes, Point p, double tol) {
  for (std::size_t s = 0; s < shapes.size(); ++s)
    if (shapes[s].region.contains(p, tol)) return static_cast<int>(s);
  return -1;
}

// Polyline samples: every point at arc length 0, step, 2·step, … ≤ length.
std::vector<Point> along(const std::vector<Point>& line, double step) {
  std::vector<Point> out;
  double carry = 0.0;  // arc length into the current segment of the next sample
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Point a = line[k], b = line[k + 1];
    const double len = std::hypot(b.x - a.x, b.z - a.z);
    double s = carry;
    for (; s <= len * (1.0 + 1e-12); s += step) {
      const double t = len > 0.0 ? std::min(1.0, s / len) : 0.0;
      out.push_back({a.x + t * (b.x - a.x), a.z + t * (b.z - a.z)});
    }
    carry = s - len;
  }
  return out;
}

double polyline_distance(Point p, const std::vector<Point>& line) {
  double d = INFINITY;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) d = std::min(d, segment_distance(p, line[k], line[k + 1]));
  return d;
}

class Builder {
 public:
  Builder(const Plan& plan, uint64_t seed) : plan_(plan), seed_(seed) {}

  Assembly build() {
    validate();
    a_.thickness = plan_.thickness;
    for (const Shape& s : plan_.shapes) shape_div_.push_back(a_.division_index(s.division));
    for (const RebarLine& l : plan_.rebars) rebar_div_.push_back(a_.division_index(l.division));
    bounds_ = plan_.shapes.front().region.bounds();
    for (const Shape& s : plan_.shapes) {
      const Rect b = s.region.bounds();
      bounds_ = {std::min(bounds_.x0, b.x0), std::min(bounds_.z0, b.z0), std::max(bounds_.x1, b.x1),
                 std::max(bounds_.z1, b.z1)};
    }
    if (plan_.packing.kind == PackingKind::triangular) {
      lattice();
      rebars_through(true);
    } else {
      random_fill();
    }
    append_supports();
    joints();
    return std::move(a_);
  }

 private:
  void validate() const {
    if (plan_.shapes.empty()) throw InputError("structure.shapes: expected at least one shape");
    plan_.packing.validate("structure.packing");
    for (std::size_t s = 0; s < plan_.shapes.size(); ++s) {
      const std::string key = "structure.shapes[" + std::to_string(s) + "]";
      if (plan_.shapes[s].division.empty()) throw InputError(key + ".division: expected a name");
      if (plan_.shapes[s].region.vertices.size() < 3 || !(plan_.shapes[s].region.area() > 0.0))
        throw InputError(key + ": expected a rectangle or a polygon of at least three vertices and positive area");
    }
    for (std::size_t k = 0; k < plan_.rebars.size(); ++k) {
      const std::string key = "structure.rebars[" + std::to_string(k) + "]";
      if (plan_.rebars[k].points.size() < 2) throw InputError(key + ".points: expected at least two points");
      if (plan_.rebars[k].division.empty()) throw InputError(key + ".division: expected a name");
      if (plan_.rebars[k].diameter < 0.0) throw InputError(key + ".diameter: expected a positive length or 0 (mean size), got " + num(plan_.rebars[k].diameter));
    }
    if (plan_.supports == Supports::ground) {
      if (plan_.ground.rows < 1) throw InputError("structure.ground.rows: expected at least 1, got " + std::to_string(plan_.ground.rows));
      if (plan_.ground.margin < 0.0) throw InputError("structure.ground.margin: expected a length ≥ 0, got " + num(plan_.ground.margin));
      if (plan_.ground.diameter < 0.0) throw InputError("structure.ground.diameter: expected a positive length or 0 (packing size), got " + num(plan_.ground.diameter));
    }
    if (plan_.supports == Supports::platens) {
      if (plan_.platen_rows < 1) throw InputError("structure.platen_rows: expected at least 1, got " + std::to_string(plan_.platen_rows));
      if (plan_.platen_diameter < 0.0) throw InputError("structure.platen_diameter: expected a positive length or 0 (packing size), got " + num(plan_.platen_diameter));
    }
    if (!(plan_.thickness > 0.0)) throw InputError("structure.thickness: expected a positive length, got " + num(plan_.thickness));
  }

  void add_structure_disc(double x, double z, double r, double zmin) {
    const int s = shape_at(plan_.shapes, {x, std::max(z, zmin)}, 1e-9 * r);
    if (s >= 0) a_.add(x, z, r, shape_div_[s]);
  }

  // Support rows; for the lattice they continue it (rows −1, −2, … and n, n+1, …), otherwise
  // they are flat rows touching the structure's bottom (or top) face.
  double support_diameter() const {
    const double given = plan_.supports == Supports::ground ? plan_.ground.diameter : plan_.platen_diameter;
    if (given > 0.0) return given;
    if (plan_.packing.kind == PackingKind::triangular) return plan_.packing.diameter;
    return plan_.supports == Supports::ground ? plan_.packing.sizes.mean() : plan_.packing.sizes.smallest();
  }
  bool lattice_supports() const {
    return plan_.packing.kind == PackingKind::triangular &&
           std::abs(support_diameter() - plan_.packing.diameter) <= 1e-12 * plan_.packing.diameter;
  }
  int support_rows() const { return plan_.supports == Supports::ground ? plan_.ground.rows : plan_.platen_rows; }
  double margin() const { return plan_.supports == Supports::ground ? plan_.ground.margin : 0.0; }

  Discs bottom_supports() const {
    Discs out;
    const double ds = support_diameter(), rs = 0.5 * ds;
    const double xlo = bounds_.x0 - margin() + rs, xhi = bounds_.x1 + margin() - rs;
    if (lattice_supports()) {
      const double d = plan_.packing.diameter, r = 0.5 * d;
      add_rows(out, bounds_.x0 + r, bounds_.z0 + r - d * kRowPitch, -1, support_rows(), 1, d, xlo, xhi);
    } else {
      add_rows(out, xlo, bounds_.z0 - rs, -1, support_rows(), 0, ds, xlo, xhi);
    }
    return out;
  }

  void lattice() {
    const double d = plan_.packing.diameter, r = 0.5 * d, h = d * kRowPitch, tol = 1e-9 * d;
    if (bounds_.width() < d - tol || bounds_.height() < d - tol)
      throw InputError("structure.packing.diameter: " + num(d) + " m discs do not fit in the " + num(bounds_.width()) +
                       " m × " + num(bounds_.height()) + " m structure");
    const double rows = std::floor((bounds_.height() - d + tol) / h) + 1.0;
    const double cols = std::floor((bounds_.width() - d + tol) / d) + 1.0;
    if (!(rows * cols <= kMaxDiscs))
      throw InputError("structure.packing.diameter: " + num(d) + " m discs in a " + num(bounds_.width()) + " m × " +
                       num(bounds_.height()) + " m structure would be more than the " + num(kMaxDiscs) +
                       " discs a model may have");
    lattice_rows_ = static_cast<long>(rows);
    for (long j = 0; j < lattice_rows_; ++j) {
      const double z = bounds_.z0 + r + static_cast<double>(j) * h;
      const double x0 = bounds_.x0 + r + ((j & 1) ? r : 0.0);
      const long cols = static_cast<long>(std::floor((bounds_.x1 - r + tol - x0) / d)) + 1;
      for (long i = 0; i < cols; ++i) add_structure_disc(x0 + static_cast<double>(i) * d, z, r, -INFINITY);
    }
  }

  void random_fill() {
    const SizeDistribution& sizes = plan_.packing.sizes;
    const double dmin = sizes.smallest();
    if (!(bounds_.width() * bounds_.height() / (dmin * dmin * kRowPitch) <= kMaxDiscs))
      throw InputError("structure.packing: " + num(dmin) + " m gravel in a " + num(bounds_.width()) + " m × " +
                       num(bounds_.height()) + " m structure would be more than the " + num(kMaxDiscs) +
                       " discs a model may have");
    Discs floor;
    if (plan_.supports != Supports::none) {
      // Deposit on the top row of the supports, so the lowest discs touch them.
      bottom_ = bottom_supports();
      const double ztop = *std::max_element(bottom_.z.begin(), bottom_.z.end());
      for (std::size_t i = 0; i < bottom_.size(); ++i)
        if (bottom_.z[i] >= ztop - 1e-9 * bottom_.radius[i]) floor.add(bottom_.x[i], bottom_.z[i], bottom_.radius[i]);
    }
    const Discs bars = lay_bars();
    const Discs fill = random(Region::rectangle(bounds_), sizes, seed_, Keep::centre, floor, bars);
    for (std::size_t i = 0; i < fill.size(); ++i) add_structure_disc(fill.x[i], fill.z[i], fill.radius[i], bounds_.z0);
    for (std::size_t i = 0; i < bars.size(); ++i) a_.add(bars.x[i], bars.z[i], bars.radius[i], bar_div_[i]);
    rebars_through(false);
  }

  // The cheapest chain of discs from p0 to p1 through neighbours with a gap of at most
  // reach·(r_i + r_j) − r_i − r_j, each within `band` of the segment (Dijkstra); it may pass
  // through laid discs (a bar it crosses), which the caller leaves as they are. It starts at a
  // free disc that touches (within reach) a laid disc near p0, or at `from`, or at the free disc
  // nearest p0, and ends at one that touches a laid disc near p1 (else at the free disc nearest
  // p1). A link costs its length, twice its run across the segment, four times its gap, and its
  // end's distance from the segment: touching links along the line, near it.
  std::vector<int32_t> chain(Point p0, Point p1, const std::vector<bool>& laid, const CellGrid& grid, double band,
                             double reach, int32_t from) const {
    const double len = std::hypot(p1.x - p0.x, p1.z - p0.z);
    if (!(len > 0.0)) return {};
    const double ux = (p1.x - p0.x) / len, uz = (p1.z - p0.z) / len;
    const auto along_of = [&](std::size_t i) { return (a_.x[i] - p0.x) * ux + (a_.z[i] - p0.z) * uz; };
    const auto off_of = [&](std::size_t i) { return std::abs(-(a_.x[i] - p0.x) * uz + (a_.z[i] - p0.z) * ux); };
    const auto touches = [&](std::size_t i, std::size_t j) {
      return std::hypot(a_.x[j] - a_.x[i], a_.z[j] - a_.z[i]) <= reach * (a_.radius[i] + a_.radius[j]);
    };
    const auto inside = [&](std::size_t i) {
      const double s = along_of(i);
      return off_of(i) <= band && s >= -band && s <= len + band;
    };
    const auto usable = [&](std::size_t i) { return !laid[i] && inside(i); };
    // The discs that hook onto a laid disc (a bar) within `band` of an end point.
    const auto hooks = [&](Point p) {
      std::vector<int32_t> out;
      grid.for_each_near(p.x, p.z, [&](int32_t b) {
        const auto bb = static_cast<std::size_t>(b);
        if (!laid[bb] || std::hypot(a_.x[bb] - p.x, a_.z[bb] - p.z) > band) return;
        grid.for_each_near(a_.x[bb], a_.z[bb], [&](int32_t c) {
          const auto cc = static_cast<std::size_t>(c);
          if (usable(cc) && touches(bb, cc) && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
        });
      });
      if (out.empty()) {
        int32_t best = -1;
        double best_d = INFINITY;
        grid.for_each_near(p.x, p.z, [&](int32_t c) {
          const double dd = std::hypot(a_.x[static_cast<std::size_t>(c)] - p.x, a_.z[static_cast<std::size_t>(c)] - p.z);
          if (usable(static_cast<std::size_t>(c)) && (dd < best_d || (dd == best_d && c < best))) { best_d = dd; best = c; }
        });
        if (best >= 0) out.push_back(best);
      }
      std::sort(out.begin(), out.end());
      return out;
    };
    const std::vector<int32_t> starts = from >= 0 ? std::vector<int32_t>{from} : hooks(p0), ends = hooks(p1);
    if (starts.empty() || ends.empty()) return {};
    std::vector<double> cost(a_.size(), INFINITY);
    std::vector<int32_t> back(a_.size(), -1);
    using Item = std::pair<double, int32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int32_t s0 : starts) {
      cost[static_cast<std::size_t>(s0)] = off_of(static_cast<std::size_t>(s0));
      queue.push({cost[static_cast<std::size_t>(s0)], s0});
    }
    int32_t reached = -1;
    while (!queue.empty()) {
      const double c = queue.top().first;  // not a structured binding: clang's lambdas cannot capture one
      const int32_t at = queue.top().second;
      queue.pop();
      const auto i = static_cast<std::size_t>(at);
      if (c > cost[i]) continue;
      if (std::binary_search(ends.begin(), ends.end(), at)) { reached = at; break; }
      grid.for_each_near(a_.x[i], a_.z[i], [&](int32_t jj) {
        const auto j = static_cast<std::size_t>(jj);
        // A laid disc inside the band (a bar the stirrup crosses) is passed through: the stirrup
        // hooks around it, and the path keeps it as the bar's (rebars_through).
        if (j == i || !inside(j) || !touches(i, j)) return;
        const double dx = a_.x[j] - a_.x[i], dz = a_.z[j] - a_.z[i];
        const double link = std::hypot(dx, dz);
        const double step = link + 2.0 * std::abs(-dx * uz + dz * ux) + off_of(j) + 4.0 * (link - a_.radius[i] - a_.radius[j]);
        if (c + step < cost[j]) {
          cost[j] = c + step;
          back[j] = at;
          queue.push({cost[j], jj});
        }
      });
    }
    std::vector<int32_t> path;
    for (int32_t at = reached; at >= 0; at = back[static_cast<std::size_t>(at)]) path.push_back(at);
    std::reverse(path.begin(), path.end());
    return path;
  }

  // The packing's discs along a line become its bar discs: every line in a triangular packing,
  // and the lines marked `through` (stirrups) in a random one. A disc already a bar's (laid
  // touching, or an earlier line's) stays that bar's.
  //
  // Lattice: the line is sampled at d/8; each sample takes its nearest disc if that lies within
  // d/2 of the line, so the bar is a chain of touching lattice neighbours.
  //
  // Random: each segment is the cheapest chain of neighbours (gap ≤ 50% of the two radii: the
  // bonding range α = 1.5 of the bundled random materials) within the largest diameter of it, from a disc that
  // hooks onto the bar at its start to one that hooks onto the bar at its end (chain()): long,
  // nearly aligned links, not every disc the line touches (two discs side by side would put
  // steel across the line).
  void rebars_through(bool all) {
    if (plan_.rebars.empty()) return;
    const bool lattice = plan_.packing.kind == PackingKind::triangular;
    const double d = lattice ? plan_.packing.diameter : plan_.packing.sizes.largest(), reach = 1.5;
    CellGrid grid(bounds_.x0, bounds_.z0, bounds_.x1, bounds_.z1, lattice ? d : reach * d);
    for (std::size_t i = 0; i < a_.size(); ++i) grid.insert(static_cast<int32_t>(i), a_.x[i], a_.z[i]);
    std::vector<bool> laid(a_.size(), false);
    for (std::size_t i = 0; i < a_.size(); ++i)
      laid[i] = std::find(rebar_div_.begin(), rebar_div_.end(), a_.division[i]) != rebar_div_.end();
    for (std::size_t k = 0; k < plan_.rebars.size(); ++k) {
      if (!all && !plan_.rebars[k].through) continue;
      const std::vector<Point>& line = plan_.rebars[k].points;
      std::vector<int32_t> mine;
      const auto nearest = [&](Point p) {
        int32_t best = -1;
        double best_d2 = INFINITY;
        grid.for_each_near(p.x, p.z, [&](int32_t i) {
          const double d2 = (a_.x[i] - p.x) * (a_.x[i] - p.x) + (a_.z[i] - p.z) * (a_.z[i] - p.z);
          if (d2 < best_d2 || (d2 == best_d2 && i < best)) { best_d2 = d2; best = i; }
        });
        return best;
      };
      if (lattice) {
        for (const Point& p : along(line, d / 8.0)) {
          const int32_t best = nearest(p);
          if (best < 0 || laid[static_cast<std::size_t>(best)]) continue;
          const auto b = static_cast<std::size_t>(best);
          if (polyline_distance({a_.x[b], a_.z[b]}, line) <= a_.radius[b] * (1.0 + 1e-9)) {
            a_.division[b] = rebar_div_[k];
            mine.push_back(best);
          }
        }
      } else {
        for (std::size_t g = 0; g + 1 < line.size(); ++g) {
          const std::vector<int32_t> path = chain(line[g], line[g + 1], laid, grid, d, reach, mine.empty() ? -1 : mine.back());
          for (int32_t i : path) {
            if (laid[static_cast<std::size_t>(i)]) continue;  // a bar it crosses stays the bar's
            mine.push_back(i);
            laid[static_cast<std::size_t>(i)] = true;
          }
        }
        for (int32_t i : mine) a_.division[static_cast<std::size_t>(i)] = rebar_div_[k];
      }
      for (int32_t i : mine) laid[static_cast<std::size_t>(i)] = true;
    }
  }

  // Random packing: rebar discs laid touching along each line, from its first point; a disc
  // whose centre is outside every shape, or that would overlap an earlier bar disc (a bend, a
  // crossing) or a support, is left out. The packing then grows around them (packing.hpp,
  // `fixed`), so concrete touches the bars without replacing or moving discs.
  Discs lay_bars() {
    Discs bars;
    if (plan_.rebars.empty()) return bars;
    const SizeDistribution& sizes = plan_.packing.sizes;
    double rmax = 0.0;
    for (double r : bottom_.radius) rmax = std::max(rmax, r);
    for (const RebarLine& l : plan_.rebars) rmax = std::max(rmax, 0.5 * (l.diameter > 0.0 ? l.diameter : sizes.mean()));
    const Rect g = bounds_.inset(-2.0 * rmax);
    CellGrid grid(g.x0, g.z0, g.x1, g.z1, 2.0 * rmax);
    Discs taken = bottom_;  // what a new bar disc must not overlap
    for (std::size_t i = 0; i < taken.size(); ++i) grid.insert(static_cast<int32_t>(i), taken.x[i], taken.z[i]);
    for (std::size_t k = 0; k < plan_.rebars.size(); ++k) {
      if (plan_.rebars[k].through) continue;  // made of the packing's discs (rebars_through)
      const double rb = 0.5 * (plan_.rebars[k].diameter > 0.0 ? plan_.rebars[k].diameter : sizes.mean());
      for (const Point& p : along(plan_.rebars[k].points, 2.0 * rb)) {
        bool clear = shape_at(plan_.shapes, p, 1e-9 * rb) >= 0;  // as in the lattice: inside a member
        grid.for_each_near(p.x, p.z, [&](int32_t j) {
          clear = clear && std::hypot(taken.x[j] - p.x, taken.z[j] - p.z) >= (rb + taken.radius[j]) * (1.0 - 1e-9);
        });
        if (!clear) continue;
        bars.add(p.x, p.z, rb);
        bar_div_.push_back(rebar_div_[k]);
        taken.add(p.x, p.z, rb);
        grid.insert(static_cast<int32_t>(taken.size() - 1), p.x, p.z);
      }
    }
    return bars;
  }

  void append_supports() {
    if (plan_.supports == Supports::none) return;
    const bool ground = plan_.supports == Supports::ground;
    support_div_ = a_.division_index(ground ? "ground" : "platen");
    const int32_t below = a_.support_index(ground ? "ground" : "platen_bottom");
    const Discs bottom = plan_.packing.kind == PackingKind::random ? bottom_ : bottom_supports();
    for (std::size_t i = 0; i < bottom.size(); ++i) a_.add(bottom.x[i], bottom.z[i], bottom.radius[i], support_div_, below);
    if (ground) return;
    const int32_t above = a_.support_index("platen_top");
    Discs top;
    const double ds = support_diameter(), rs = 0.5 * ds;
    const double xlo = bounds_.x0 + rs, xhi = bounds_.x1 - rs;
    if (lattice_supports()) {
      const double d = plan_.packing.diameter, r = 0.5 * d;
      const long n = lattice_rows_;
      add_rows(top, bounds_.x0 + r, bounds_.z0 + r + static_cast<double>(n) * d * kRowPitch, +1, plan_.platen_rows,
               static_cast<int>(n & 1), d, xlo, xhi);
    } else {
      double ztop = bounds_.z1;  // random: the ceiling; lattice: the top of its last row
      if (plan_.packing.kind == PackingKind::triangular)
        ztop = bounds_.z0 + plan_.packing.diameter * (1.0 + kRowPitch * static_cast<double>(lattice_rows_ - 1));
      add_rows(top, xlo, ztop + rs, +1, plan_.platen_rows, 0, ds, xlo, xhi);
    }
    for (std::size_t i = 0; i < top.size(); ++i) a_.add(top.x[i], top.z[i], top.radius[i], support_div_, above);
  }

  void joints() {
    for (std::size_t k = 0; k < plan_.joints.size(); ++k) {
      const JointRule& rule = plan_.joints[k];
      const std::string key = "structure.joints[" + std::to_string(k) + "]";
      const int32_t ia = find_division(rule.a, key + ".a"), ib = find_division(rule.b, key + ".b");
      if (ia == ib) throw InputError(key + ": expected two different divisions, got \"" + rule.a + "\" twice");
      bool duplicate = false;
      for (const solver::Joint& j : a_.joints) {
        if ((j.a == ia && j.b == ib) || (j.a == ib && j.b == ia)) {
          if (j.kind != rule.kind)
            throw InputError(key + ": \"" + rule.a + "\"–\"" + rule.b + "\" is already given with another kind");
          duplicate = true;
        }
      }
      if (!duplicate) a_.joints.push_back({ia, ib, rule.kind});
    }
  }
  int32_t find_division(const std::string& name, const std::string& key) const {
    for (std::size_t k = 0; k < a_.division_names.size(); ++k)
      if (a_.division_names[k] == name) return static_cast<int32_t>(k);
    std::string known;
    for (const std::string& n : a_.division_names) known += (known.empty() ? "" : ", ") + n;
    throw InputError(key + ": unknown division \"" + name + "\" (known: " + known + ")");
  }

  const Plan& plan_;
  uint64_t seed_;
  Assembly a_;
  Rect bounds_;
  std::vector<int32_t> shape_div_, rebar_div_, bar_div_;
  int32_t support_div_ = -1;
  long lattice_rows_ = 0;
  Discs bottom_;  // random packing: the bottom supports it was deposited on
};

Shape rect(const std::string& division, double x0, double z0, double x1, double z1) {
  return {division, Region::rectangle(x0, z0, x1, z1)};
}

void check_fits(double size, double length, const std::string& key) {
  require_positive(length, key);
  if (length < size)
    throw InputError(key + ": " + num(length) + " m is smaller than one disc (" + num(size) + " m)");
}

}  // namespace

void PackingSpec::validate(const std::string& key) const {
  if (kind == PackingKind::triangular) require_positive(diameter, key + ".diameter");
  else sizes.validate(key.c_str());
}

RebarLength rebar_length_from(std::string_view word, const std::string& key) {
  if (word == "long") return RebarLength::full;
  if (word == "short") return RebarLength::half;
  throw InputError(key + ": expected \"long\" or \"short\", got \"" + std::string(word) + "\"");
}

// A structure template standing on its ground: the spec's packing, ground and thickness.
template <typename Spec>
Assembly build_on_ground(Plan plan, const Spec& spec, uint64_t seed) {
  plan.packing = spec.packing;
  plan.supports = Supports::ground;
  plan.ground = spec.ground;
  plan.thickness = spec.thickness;
  return Builder(plan, seed).build();
}

Assembly make_specimen(const SpecimenSpec& spec, uint64_t seed) {
  spec.packing.validate("structure.packing");
  check_fits(spec.packing.largest(), spec.width, "structure.width");
  check_fits(spec.packing.largest(), spec.height, "structure.height");
  Plan plan;
  plan.shapes = {rect("specimen", 0.0, 0.0, spec.width, spec.height)};
  plan.packing = spec.packing;
  plan.supports = Supports::platens;
  plan.platen_rows = spec.platen_rows;
  plan.platen_diameter = spec.platen_diameter;
  plan.joints = {{"specimen", "platen", spec.platen_joint}};
  plan.thickness = spec.thickness;
  Assembly a = Builder(plan, seed).build();
  if (spec.grip_faces) grip_specimen_faces(a);
  return a;
}

SpecimenGrip grip_specimen_faces(Assembly& a) {
  const int32_t top = a.support_index("platen_top"), bottom = a.support_index("platen_bottom");
  double zlo = 1e300, zhi = -1e300, dmax = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.support[k] != 0) continue;
    zlo = std::min(zlo, a.z[k] - a.radius[k]);
    zhi = std::max(zhi, a.z[k] + a.radius[k]);
    dmax = std::max(dmax, 2.0 * a.radius[k]);
  }
  if (!(dmax > 0.0)) return {};
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.support[k] != 0) continue;
    if (a.z[k] > zhi - dmax) a.support[k] = static_cast<uint8_t>(top);
    else if (a.z[k] < zlo + dmax) a.support[k] = static_cast<uint8_t>(bottom);
  }
  return {(zhi - dmax) - (zlo + dmax), dmax};
}

// Checks shared by the two frame templates; returns the largest disc diameter.
static double check_frame_members(const PackingSpec& packing, double column_width, double beam_depth, double span,
                                  double height) {
  packing.validate("structure.packing");
  const double d = packing.largest();
  check_fits(d, column_width, "structure.column_width");
  check_fits(d, beam_depth, "structure.beam_depth");
  require_positive(span, "structure.span");
  require_positive(height, "structure.height");
  return d;
}

Assembly make_frame(const FrameSpec& spec, uint64_t seed) {
  const double d = check_frame_members(spec.packing, spec.column_width, spec.beam_depth, spec.span, spec.height);
  if (!(spec.span > 2.0 * spec.column_width))
    throw InputError("structure.span: expected more than two column widths (" + num(2.0 * spec.column_width) + " m), got " + num(spec.span));
  if (!(spec.height > spec.beam_depth))
    throw InputError("structure.height: expected more than the beam depth (" + num(spec.beam_depth) + " m), got " + num(spec.height));
  if (spec.footing_height < 0.0) throw InputError("structure.footing_height: expected a length ≥ 0, got " + num(spec.footing_height));
  if (spec.footing_overhang < 0.0) throw InputError("structure.footing_overhang: expected a length ≥ 0, got " + num(spec.footing_overhang));
  const bool footing = spec.footing_height > 0.0;
  if (footing) check_fits(d, spec.footing_height, "structure.footing_height");
  const double hf = footing ? spec.footing_height : 0.0;
  const double top = hf + spec.height, soffit = top - spec.beam_depth;
  Plan plan;
  plan.shapes = {rect("column_left", 0.0, hf, spec.column_width, soffit),
                 rect("column_right", spec.span - spec.column_width, hf, spec.span, soffit),
                 rect("beam", 0.0, soffit, spec.span, top)};
  plan.joints = {{"column_left", "beam", JointKind::bonded}, {"column_right", "beam", JointKind::bonded}};
  if (footing) {
    plan.shapes.push_back(rect("footing", -spec.footing_overhang, 0.0, spec.span + spec.footing_overhang, hf));
    plan.joints.push_back({"footing", "column_left", JointKind::bonded});
    plan.joints.push_back({"footing", "column_right", JointKind::bonded});
    plan.joints.push_back({"ground", "footing", JointKind::bonded});
  } else {
    plan.joints.push_back({"ground", "column_left", JointKind::bonded});
    plan.joints.push_back({"ground", "column_right", JointKind::bonded});
  }
  return build_on_ground(std::move(plan), spec, seed);
}

Assembly make_wall(const WallSpec& spec, uint64_t seed) {
  spec.packing.validate("structure.packing");
  check_fits(spec.packing.largest(), spec.width, "structure.width");
  check_fits(spec.packing.largest(), spec.height, "structure.height");
  Plan plan;
  plan.shapes = {rect("wall", 0.0, 0.0, spec.width, spec.height)};
  plan.joints = {{"ground", "wall", JointKind::bonded}};
  return build_on_ground(std::move(plan), spec, seed);
}

Assembly make_framed_wall(const FramedWallSpec& spec, uint64_t seed) {
  const double d = check_frame_members(spec.packing, spec.column_width, spec.beam_depth, spec.span, spec.height);
  if (!(spec.span - 2.0 * spec.column_width >= d))
    throw InputError("structure.span: expected room for the wall between the columns, got " + num(spec.span));
  if (!(spec.height - spec.beam_depth >= d))
    throw InputError("structure.height: expected room for the wall under the beam, got " + num(spec.height));
  const double soffit = spec.height - spec.beam_depth;
  const double cw = spec.column_width;
  Plan plan;
  plan.shapes = {rect("wall", cw, 0.0, spec.span - cw, soffit), rect("column_left", 0.0, 0.0, cw, soffit),
                 rect("column_right", spec.span - cw, 0.0, spec.span, soffit),
                 rect("beam", 0.0, soffit, spec.span, spec.height)};
  const JointKind wf = spec.wall_frame_joint;
  plan.joints = {{"column_left", "beam", JointKind::bonded}, {"column_right", "beam", JointKind::bonded},
                 {"wall", "column_left", wf},   {"wall", "column_right", wf},
                 {"wall", "beam", wf},          {"ground", "wall", JointKind::bonded},
                 {"ground", "column_left", JointKind::bonded}, {"ground", "column_right", JointKind::bonded}};
  return build_on_ground(std::move(plan), spec, seed);
}

Assembly make_rc_pier(const RcPierSpec& spec, uint64_t seed) {
  spec.packing.validate("structure.packing");
  check_fits(spec.packing.largest(), spec.width, "structure.width");
  check_fits(spec.packing.largest(), spec.height, "structure.height");
  const PierRebars& rb = spec.rebars;
  if (rb.count < 1) throw InputError("structure.rebars.count: expected at least 1, got " + std::to_string(rb.count));
  require_positive(rb.cover, "structure.rebars.cover");
  if (!(2.0 * rb.cover < spec.width) && rb.count > 1)
    throw InputError("structure.rebars.cover: expected less than half the width (" + num(0.5 * spec.width) + " m), got " + num(rb.cover));
  if (rb.diameter < 0.0) throw InputError("structure.rebars.diameter: expected a positive length or 0 (mean size), got " + num(rb.diameter));
  Plan plan;
  plan.shapes = {rect("concrete", 0.0, 0.0, spec.width, spec.height)};
  const bool lattice = spec.packing.kind == PackingKind::triangular;
  const double db = lattice ? spec.packing.diameter : (rb.diameter > 0.0 ? rb.diameter : spec.packing.sizes.mean());
  const double end = rb.length == RebarLength::full ? spec.height : 0.5 * spec.height;
  // Lattice: the discs within d/2 of the axis from z = 0; random: touching discs from z = d/2.
  const double z_first = lattice ? 0.0 : 0.5 * db;
  const double z_last = lattice ? end : (rb.length == RebarLength::full ? end - 0.5 * db : end);
  for (int k = 0; k < rb.count; ++k) {
    const double x = rb.count == 1 ? 0.5 * spec.width
                                   : rb.cover + (spec.width - 2.0 * rb.cover) * k / static_cast<double>(rb.count - 1);
    plan.rebars.push_back({{{x, z_first}, {x, z_last}}, "rebar", rb.diameter});
  }
  plan.joints = {{"concrete", "rebar", JointKind::bonded}, {"ground", "concrete", JointKind::bonded}};
  if (rb.stirrup_lines > 0.0) {
    if (rb.count < 2) throw InputError("structure.stirrups: expected at least 2 bar lines (rebars.count) for the stirrups to hook around");
    // After the bars, so that a stirrup stops at the bar discs it meets; made of the packing's
    // discs the line passes through, as a lattice bar is (rebars_through), so that the concrete
    // between two lines is packed as densely as elsewhere.
    for (double z = 0.5 * rb.stirrup_lines; z < spec.height - db; z += rb.stirrup_lines) {
      // In a lattice, along the nearest row of discs (a straight chain, not a zigzag between rows).
      const double h = db * kRowPitch, zr = lattice ? 0.5 * db + std::round((z - 0.5 * db) / h) * h : z;
      plan.rebars.push_back({{{rb.cover, zr}, {spec.width - rb.cover, zr}}, "stirrup", 0.0, true});
    }
    if (plan.rebars.back().division != "stirrup")
      throw InputError("structure.stirrups: expected at least one stirrup line below the top, got lines every " +
                       num(rb.stirrup_lines) + " m in a pier " + num(spec.height) + " m high");
    plan.joints.push_back({"stirrup", "concrete", JointKind::bonded});
    plan.joints.push_back({"stirrup", "rebar", JointKind::bonded});
  }
  if (rb.anchored) plan.joints.push_back({"ground", "rebar", JointKind::bonded});
  return build_on_ground(std::move(plan), spec, seed);
}

Assembly make_geometry(const GeometrySpec& spec, uint64_t seed) {
  Plan plan;
  plan.shapes = spec.shapes;
  plan.rebars = spec.rebars;
  plan.joints = spec.joints;
  plan.packing = spec.packing;
  plan.supports = spec.ground ? Supports::ground : Supports::none;
  plan.ground = spec.ground_spec;
  plan.thickness = spec.thickness;
  return Builder(plan, seed).build();
}

Assembly triangular_block(int64_t nx, int64_t nz, double d, BlockSupport support, int support_rows) {
  if (nx < 1 || nz < 1) throw InputError("block: expected at least one disc each way, got " + std::to_string(nx) + " × " + std::to_string(nz));
  require_positive(d, "block.diameter");
  if (support != BlockSupport::none && support_rows < 1)
    throw InputError("block.support_rows: expected at least 1, got " + std::to_string(support_rows));
  const int64_t srows = support == BlockSupport::none ? 0 : (support == BlockSupport::ground ? 1 : 2) * support_rows;
  // Counted in double first, so an absurd size is an error, not an overflow.
  if (!(double(nx) * (double(nz) + double(srows)) <= kMaxDiscs))
    throw InputError("block: " + std::to_string(nx) + " × " + std::to_string(nz) + " discs is more than the " +
                     num(kMaxDiscs) + " a model may have");
  const std::size_t n = static_cast<std::size_t>(nx * (nz + srows));
  Assembly a;
  a.x.reserve(n); a.z.reserve(n); a.radius.reserve(n); a.division.reserve(n); a.support.reserve(n);
  const double r = 0.5 * d, h = d * kRowPitch;
  const int32_t block = a.division_index("block");
  auto row = [&](int64_t j, int32_t div, int32_t sup) {
    const double z = r + static_cast<double>(j) * h;
    const double x0 = r + ((j & 1) ? r : 0.0);
    for (int64_t i = 0; i < nx; ++i) a.add(x0 + static_cast<double>(i) * d, z, r, div, sup);
  };
  for (int64_t j = 0; j < nz; ++j) row(j, block, 0);
  if (support == BlockSupport::ground) {
    const int32_t div = a.division_index("ground"), sup = a.support_index("ground");
    for (int64_t k = 1; k <= support_rows; ++k) row(-k, div, sup);
    a.joints.push_back({div, block, JointKind::bonded});
  } else if (support == BlockSupport::platens) {
    const int32_t div = a.division_index("platen");
    const int32_t below = a.support_index("platen_bottom"), above = a.support_index("platen_top");
    for (int64_t k = 1; k <= support_rows; ++k) row(-k, div, below);
    for (int64_t k = 0; k < support_rows; ++k) row(nz + k, div, above);
    a.joints.push_back({div, block, JointKind::bonded});
  }
  return a;
}

}  // namespace mdem::structures
