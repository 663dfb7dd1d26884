// FNV-1a, 64 bits: a stable, platform-independent hash of text, for
// fingerprints that name content (a scenario, a sweep) across runs and
// machines. Not a cryptographic hash.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace lblcheck {

uint64_t fnv1a64(std::string_view text);

// fnv1a64 as 16 lower-case hex digits.
std::string fnv1a64_hex(std::string_view text);

}  // namespace lblcheck
