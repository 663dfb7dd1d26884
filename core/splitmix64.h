// splitmix64 (Steele, Lea and Flood, 2014): the harness's one portable
// pseudo-random stream and 64-bit mixer. Defined here by its arithmetic, not
// by <random>, so that the same seed gives the same cases, noise and shard
// assignment on every platform and standard library.
#pragma once

#include <cstdint>

namespace lblcheck {

// Advances `state` and returns the next value of its stream.
inline uint64_t splitmix64_next(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The value a stream started at `x` gives first: a well-mixed hash of x.
inline uint64_t splitmix64_hash(uint64_t x) {
  return splitmix64_next(x);
}

}  // namespace lblcheck
