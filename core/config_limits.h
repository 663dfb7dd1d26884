// Limits every configuration shares, whatever reads it: a scenario file is
// refused beyond them (naming the field) before any estimator is opened.
#pragma once

#include <cstddef>

namespace lblcheck {

// The most beacons a configuration may hold: what the plugin ABI carries
// (LBLCHECK_MAX_BEACONS; transport/abi_convert.cpp asserts they agree).
inline constexpr std::size_t kMaxConfigBeacons = 16;

}  // namespace lblcheck
