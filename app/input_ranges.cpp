// The bounds of app/input_ranges.hpp that take more than one key.
#include "app/input_ranges.hpp"

#include <fmt/format.h>

namespace mdem::app::ranges {

void check_disc_count(const Node& at, double width, double height, double d_min) {
  const double most = width * height / (0.25 * 3.141592653589793 * d_min * d_min);
  if (!(most <= kMaxDiscs))
    at.fail(fmt::format("expected at most {:g} discs, got up to {:.3g}: {:g} m x {:g} m of discs down to {:g} mm; "
                        "a coarser packing or a smaller structure", kMaxDiscs, most, width, height, d_min * 1e3));
}

}  // namespace mdem::app::ranges
