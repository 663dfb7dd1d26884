// The one pseudo-random stream of the conformance cases (genomes, layouts,
// noise): splitmix64, so the same seed gives the same cases on every
// platform and compiler.
#pragma once

#include <cstdint>

#include "core/splitmix64.h"

namespace lblcheck::conformance {

inline uint64_t splitmix64(uint64_t& state) {
  return splitmix64_next(state);
}

// Uniform in [0, 1) from the stream's top 53 bits.
inline double unit(uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

}  // namespace lblcheck::conformance
