// The small mix of the calibration tests: C30-like targets on ~100-disc specimens (seconds per
// calibration). One seed's f'c jumps by a few percent where its crack path branches as κ
// changes; over six seeds f'c/f_t rises with κ with bumps of about 2% (measured on κ = 2.2 ...
// 3.1 in steps of 5%).
#pragma once
#include <cstdint>
#include <vector>

#include "calibrate/calibrate.hpp"

namespace mdem::test {

inline calibrate::Mix small_mix(std::vector<uint64_t> seeds = {1, 2, 3, 4, 5, 6}) {
  calibrate::Mix mix;
  mix.name = "small";
  mix.youngs_modulus = 33e9;
  mix.poisson_ratio = 0.2;
  mix.density = 2400.0;
  mix.compressive_strength = 30e6;
  mix.tensile_strength = 2.9e6;
  mix.specimen.width = 0.040;
  mix.specimen.height = 0.080;
  mix.specimen.sizes = structures::SizeDistribution::uniform(0.004, 0.008);
  mix.seeds = std::move(seeds);
  mix.alpha = 1.5;
  return mix;
}

// The options of the calibration tests: both cores, no half-rate check (it doubles the tests).
inline calibrate::CalibrationOptions test_options() {
  calibrate::CalibrationOptions o;
  o.threads = 2;
  o.rate_check = false;
  return o;
}

}  // namespace mdem::test
