// The one pseudo-random stream of the conformance cases (genomes, layouts,
// noise): splitmix64, so the same seed gives the same cases on every
// platform and compiler.
#pragma once

#include <cstdint>

namespace lblcheck::conformance {

inline uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) from the stream's top 53 bits.
inline double unit(uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

}  // namespace lblcheck::conformance
