// A 64-bit FNV-1a hash of values' bytes, for keys that say whether something must be made
// again (environment maps, the settings they depend on). Not for files: the bytes of a value
// are this machine's. Depends on nothing but the standard library.
#pragma once

#include <cstddef>
#include <cstdint>

namespace specula {

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;  // the seed, then the running hash
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  // A trivially copyable value's bytes (padding included: hash fields, not structs).
  template <typename T>
  void value(const T& v) {
    bytes(&v, sizeof(v));
  }
};

}  // namespace specula
