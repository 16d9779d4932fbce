// XXH3, 64 bit (Debian's libxxhash), over the bytes of values and arrays: for checksums and
// fingerprints (solver checkpoints, model fingerprints, the calibration journal), not for
// security. Any changed byte changes it; sizes are hashed before arrays and strings, so
// ("ab", "c") and ("a", "bc") differ.
#pragma once
#include <xxhash.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

namespace mdem {

class Hasher {
 public:
  Hasher() : state_(XXH3_createState()) {
    if (!state_ || XXH3_64bits_reset(state_) != XXH_OK) throw std::bad_alloc();
  }
  ~Hasher() { XXH3_freeState(state_); }
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  void bytes(const void* p, std::size_t n) { XXH3_64bits_update(state_, p, n); }
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  template <typename T>
  void array(const std::vector<T>& v) {
    value(static_cast<uint64_t>(v.size()));
    bytes(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value(static_cast<uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  // The hash of everything so far; more may be added after.
  uint64_t digest() const { return XXH3_64bits_digest(state_); }

 private:
  XXH3_state_t* state_;
};

}  // namespace mdem
