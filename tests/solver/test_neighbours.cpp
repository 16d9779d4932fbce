// The cell-list search (solver/neighbours.hpp) against a brute-force O(N²) search, and the
// gather's incidence against its definition.
#include <gtest/gtest.h>

#include <random>

#include "solver/neighbours.hpp"

using namespace mdem::solver;

namespace {

// Scattered discs of mixed sizes, with clusters, so that cells hold from 0 to many discs.
Discs scattered(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Discs d;
  d.kin.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool cluster = k % 3 == 0;
    const double x = cluster ? 0.3 + 0.02 * u(rng) : u(rng), z = cluster ? 0.6 + 0.02 * u(rng) : 0.5 * u(rng);
    d.kin[k] = {x, z, 0.0, 0.0, 0.0, 0.002 + 0.006 * u(rng)};
  }
  return d;
}

}  // namespace

TEST(Neighbours, CellListFindsExactlyThePairsABruteForceSearchFinds) {
  const Discs d = scattered(1500, 7);
  const double scale = 1.05, extra = 0.001;
  std::vector<int32_t> want_first(d.size() + 1, 0), want_j;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const double dx = d.kin[j].x - d.kin[i].x, dz = d.kin[j].z - d.kin[i].z;
      const double reach = (d.kin[i].radius + d.kin[j].radius) * scale + extra;
      if (dx * dx + dz * dz < reach * reach) want_j.push_back(static_cast<int32_t>(j));
    }
    want_first[i + 1] = static_cast<int32_t>(want_j.size());
  }
  ASSERT_GT(want_j.size(), 2000u);  // the clusters make it dense enough to mean something
  for (int threads : {1, 2, 3}) {
    CellGrid grid;
    std::vector<int32_t> first, j;
    grid.pairs_within(d, scale, extra, first, j, threads);
    EXPECT_EQ(first, want_first) << threads << " threads";
    EXPECT_EQ(j, want_j) << threads << " threads";
    grid.release();
    grid.pairs_within(d, scale, extra, first, j, threads);  // usable again after release
    EXPECT_EQ(j, want_j);
  }
}

TEST(Neighbours, IncidenceListsEachDiscsPairsAsJInPairOrder) {
  const std::vector<int32_t> pair_j{3, 1, 3, 2, 3, 4};
  Incidence inc;
  build_incidence(5, pair_j, inc);
  EXPECT_EQ(inc.offset, (std::vector<int32_t>{0, 0, 1, 2, 5, 6}));
  EXPECT_EQ(inc.pair, (std::vector<int32_t>{1, 3, 0, 2, 4, 5}));
}
