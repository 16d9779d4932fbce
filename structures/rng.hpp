// Portable random numbers for packings: std::mt19937_64 is specified bit for bit by the
// standard, std::*_distribution is not (libstdc++ and libc++ differ), so the mapping to
// [0, 1) is written here and a seed gives the same packing on every platform.
#pragma once
#include <cstdint>
#include <random>

namespace mdem::structures {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  // Uniform on [0, 1): the top 53 bits of one draw, scaled by 2^-53 (exact in a double).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace mdem::structures
