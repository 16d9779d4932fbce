// Neighbour search: a cell list builds the Verlet list of pairs closer than r_i + r_j + skin;
// the list is rebuilt only when some disc has moved more than half the skin since the last build.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/state.hpp"

namespace mdem::solver {

class CellGrid {
 public:
  // Pairs (i < j) with |x_i − x_j| < (r_i + r_j)·scale + extra, by i (CSR: disc i's are
  // out_j[first[i]] … out_j[first[i+1] − 1], sorted by j). Exact-size output, the same for
  // any number of threads.
  void pairs_within(const Discs& d, double scale, double extra, std::vector<int32_t>& first,
                    std::vector<int32_t>& out_j, int threads = 1);
  // Frees the buffers (~14 bytes per disc) until the next build.
  void release();

 private:
  std::vector<int32_t> cell_start_, cell_items_, cell_of_;
  std::vector<int32_t> scratch_;
};

// Builds, for each disc, the pairs whose j it is (CSR), ordered by pair index.
void build_incidence(std::size_t discs, const std::vector<int32_t>& pair_j, Incidence& out);

}  // namespace mdem::solver
