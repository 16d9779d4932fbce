// FNV-1a, 64 bit, over the bytes of values and arrays: simple, no dependency, and any changed
// byte changes it. For checksums and fingerprints (checkpoints, the calibration journal), not
// for security.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace mdem::solver {

struct Fnv1a {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) { h ^= c[k]; h *= 1099511628211ull; }
  }
  template <typename T>
  void value(const T& v) { static_assert(std::is_trivially_copyable_v<T>); bytes(&v, sizeof v); }
  template <typename T>
  void array(const std::vector<T>& v) { value(static_cast<uint64_t>(v.size())); bytes(v.data(), v.size() * sizeof(T)); }
  void text(const std::string& s) { value(static_cast<uint64_t>(s.size())); bytes(s.data(), s.size()); }
};

}  // namespace mdem::solver
