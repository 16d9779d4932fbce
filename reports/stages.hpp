// Which frames become the "stages" of the paper's figures (§4: stage 1, 2, ... of a fracture).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "reports/run_file.hpp"

namespace mdem::reports {

struct Stage {
  std::size_t frame = 0;
  double time = 0;         // s, /frames/time[frame]
  std::size_t broken = 0;  // pore-springs not intact in that frame
  std::string label;       // "first crack", "5% broken, end", "t = 0.2 s", ...
};

// Pore-springs with bond_state != 0, per frame.
std::vector<std::size_t> broken_per_frame(const RunFile& run);

// Automatic (user_times empty): the first frames showing the first crack and 1%, 5% and
// 20% of the pore-springs broken, and the last frame; thresholds never reached are left
// out and frames chosen twice appear once with both labels. With user times: the frame
// nearest each time, deduplicated. In frame order.
std::vector<Stage> choose_stages(const RunFile& run, const std::vector<double>& user_times,
                                 const std::vector<std::size_t>& broken);

}  // namespace mdem::reports
