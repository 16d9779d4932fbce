// Uniform cell grid over discs for neighbour queries while packing (no solver dependency).
// Each cell holds a singly linked list of disc ids (head per cell, link per disc), so insert
// is O(1) and memory is one int per cell plus one per disc.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mdem::structures {

class CellGrid {
 public:
  CellGrid() = default;
  // Cells of side `cell` [m] over [x0, x1] × [z0, z1]; points outside go to the edge cells.
  CellGrid(double x0, double z0, double x1, double z1, double cell)
      : x0_(x0), z0_(z0), x1_(x1), cell_(cell) {
    nx_ = std::max<int64_t>(1, static_cast<int64_t>(std::ceil((x1 - x0) / cell)));
    nz_ = std::max<int64_t>(1, static_cast<int64_t>(std::ceil((z1 - z0) / cell)));
    head_.assign(static_cast<std::size_t>(nx_ * nz_), -1);
  }
  double x0() const { return x0_; }
  double x1() const { return x1_; }

  void insert(int32_t id, double x, double z) {
    if (static_cast<std::size_t>(id) >= link_.size()) link_.resize(static_cast<std::size_t>(id) + 1, -1);
    const std::size_t c = index(ix(x), iz(z));
    link_[id] = head_[c];
    head_[c] = id;
  }

  // Calls f(id) for every disc in the 3×3 cells around (x, z): all discs whose centre is
  // within one cell side of it.
  template <class F>
  void for_each_near(double x, double z, F&& f) const {
    const int64_t cx = ix(x), cz = iz(z);
    for (int64_t j = std::max<int64_t>(0, cz - 1); j <= std::min(nz_ - 1, cz + 1); ++j)
      for (int64_t i = std::max<int64_t>(0, cx - 1); i <= std::min(nx_ - 1, cx + 1); ++i)
        for (int32_t id = head_[index(i, j)]; id >= 0; id = link_[id]) f(id);
  }

  // Calls f(id) for every disc in the cells that cover the square of half-side `reach`
  // around (x, z): a superset of the discs whose centre is within `reach` of it.
  template <class F>
  void for_each_within(double x, double z, double reach, F&& f) const {
    const int64_t i0 = ix(x - reach), i1 = ix(x + reach), j0 = iz(z - reach), j1 = iz(z + reach);
    for (int64_t j = j0; j <= j1; ++j)
      for (int64_t i = i0; i <= i1; ++i)
        for (int32_t id = head_[index(i, j)]; id >= 0; id = link_[id]) f(id);
  }

 private:
  int64_t ix(double x) const { return std::clamp<int64_t>(static_cast<int64_t>(std::floor((x - x0_) / cell_)), 0, nx_ - 1); }
  int64_t iz(double z) const { return std::clamp<int64_t>(static_cast<int64_t>(std::floor((z - z0_) / cell_)), 0, nz_ - 1); }
  std::size_t index(int64_t i, int64_t j) const { return static_cast<std::size_t>(j * nx_ + i); }

  double x0_ = 0.0, z0_ = 0.0, x1_ = 0.0, cell_ = 1.0;
  int64_t nx_ = 1, nz_ = 1;
  std::vector<int32_t> head_, link_;
};

}  // namespace mdem::structures
