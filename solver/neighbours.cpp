// Cell list and Verlet pairs (see neighbours.hpp).
#include "solver/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mdem::solver {

void CellGrid::pairs_within(const Discs& d, double scale, double extra, std::vector<int32_t>& first,
                            std::vector<int32_t>& out_j, int threads) {
  const std::size_t n = d.size();
  first.assign(n + 1, 0);
  out_j.clear();
  if (n < 2) return;
  double xmin = d.kin[0].x, xmax = d.kin[0].x, zmin = d.kin[0].z, zmax = d.kin[0].z, rmax = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    xmin = std::min(xmin, d.kin[k].x); xmax = std::max(xmax, d.kin[k].x);
    zmin = std::min(zmin, d.kin[k].z); zmax = std::max(zmax, d.kin[k].z);
    rmax = std::max(rmax, d.kin[k].radius);
  }
  const double cell = std::max(2.0 * rmax * scale + extra, 1e-12);
  // Cap the grid at ~4 cells per disc so a scattered model cannot exhaust memory.
  const double max_cells = 4.0 * static_cast<double>(n) + 16.0;
  double size = cell;
  auto cells_x = [&](double s) { return std::floor((xmax - xmin) / s) + 1.0; };
  auto cells_z = [&](double s) { return std::floor((zmax - zmin) / s) + 1.0; };
  while (cells_x(size) * cells_z(size) > max_cells) size *= 1.5;
  const int nx = static_cast<int>(cells_x(size));
  const int nz = static_cast<int>(cells_z(size));
  const std::size_t ncell = static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz);

  // Counting sort of discs into cells; items in each cell stay in index order.
  cell_start_.assign(ncell + 1, 0);
  cell_of_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int cx = std::min(nx - 1, static_cast<int>((d.kin[k].x - xmin) / size));
    const int cz = std::min(nz - 1, static_cast<int>((d.kin[k].z - zmin) / size));
    cell_of_[k] = cz * nx + cx;
    ++cell_start_[static_cast<std::size_t>(cell_of_[k]) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    scratch_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) cell_items_[static_cast<std::size_t>(scratch_[cell_of_[k]]++)] = static_cast<int32_t>(k);
  }

  // Two passes over the same search, one to count and one to fill, so that the output is sized
  // exactly: growth by doubling would leave up to half of it unused for the whole run. Each
  // disc's neighbours depend on positions only, so the threads share the discs freely.
  auto neighbours_of = [&](std::size_t a, std::vector<int32_t>& found) {
    const int c = cell_of_[a];
    const int cx = c % nx, cz = c / nx;
    found.clear();
    for (int dz = -1; dz <= 1; ++dz) {
      const int zz = cz + dz;
      if (zz < 0 || zz >= nz) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = cx + dx;
        if (xx < 0 || xx >= nx) continue;
        const std::size_t cc = static_cast<std::size_t>(zz) * nx + xx;
        for (int32_t s = cell_start_[cc]; s < cell_start_[cc + 1]; ++s) {
          const int32_t b = cell_items_[static_cast<std::size_t>(s)];
          if (static_cast<std::size_t>(b) <= a) continue;
          const double rx = d.kin[b].x - d.kin[a].x, rz = d.kin[b].z - d.kin[a].z;
          const double reach = (d.kin[a].radius + d.kin[b].radius) * scale + extra;
          if (rx * rx + rz * rz < reach * reach) found.push_back(b);
        }
      }
    }
  };
  const auto count = static_cast<int64_t>(n);
#pragma omp parallel num_threads(threads)
  {
    std::vector<int32_t> found;
#pragma omp for schedule(static)
    for (int64_t a = 0; a < count; ++a) {
      neighbours_of(static_cast<std::size_t>(a), found);
      first[static_cast<std::size_t>(a) + 1] = static_cast<int32_t>(found.size());
    }
  }
  std::size_t total = 0;
  for (std::size_t a = 0; a < n; ++a) {
    total += static_cast<std::size_t>(first[a + 1]);
    if (total > static_cast<std::size_t>(std::numeric_limits<int32_t>::max()))
      throw std::runtime_error("more than 2^31 neighbour pairs: the model is too large for this build");
    first[a + 1] = static_cast<int32_t>(total);
  }
  out_j.resize(total);
#pragma omp parallel num_threads(threads)
  {
    std::vector<int32_t> found;
#pragma omp for schedule(static)
    for (int64_t a = 0; a < count; ++a) {
      neighbours_of(static_cast<std::size_t>(a), found);
      std::sort(found.begin(), found.end());
      std::copy(found.begin(), found.end(), out_j.begin() + first[static_cast<std::size_t>(a)]);
    }
  }
}

void build_incidence(std::size_t discs, const std::vector<int32_t>& pair_j, Incidence& out) {
  // Counts land one slot up, so that after the fill each offset[k] has moved to where k's
  // entries begin: no second array of write positions.
  out.offset.assign(discs + 2, 0);
  for (const int32_t j : pair_j) ++out.offset[static_cast<std::size_t>(j) + 2];
  for (std::size_t k = 2; k < discs + 2; ++k) out.offset[k] += out.offset[k - 1];
  out.pair.resize(pair_j.size());
  // Pairs are visited in index order, so each disc's entries are sorted by pair index.
  for (std::size_t p = 0; p < pair_j.size(); ++p)
    out.pair[static_cast<std::size_t>(out.offset[static_cast<std::size_t>(pair_j[p]) + 1]++)] = static_cast<int32_t>(p);
  out.offset.pop_back();
}

void CellGrid::release() {
  for (auto* v : {&cell_start_, &cell_items_, &cell_of_, &scratch_}) std::vector<int32_t>().swap(*v);
}

}  // namespace mdem::solver
