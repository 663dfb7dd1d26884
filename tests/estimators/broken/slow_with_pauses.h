// Which fixes of the `slow_with_pauses` test plugin are slow, shared by the
// plugin and the tests that know its stalls in advance.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/splitmix64.h"

namespace lblcheck::test_plugins {

enum class SlowPause { kNone, kSlow, kStall };

inline constexpr double kUsual_s = 0.002;
inline constexpr double kSlow_s = 0.020;   // 10 x usual
inline constexpr double kStall_s = 0.200;  // 100 x usual

// By the fix's position, rounded to the centimetre: one in 400 kSlow, one
// in 400 kStall.
inline SlowPause pause_kind(double x_m, double y_m) {
  const auto x_cm = static_cast<uint64_t>(std::llround(x_m * 100.0));
  const auto y_cm = static_cast<uint64_t>(std::llround(y_m * 100.0));
  const uint64_t h = splitmix64_hash(x_cm * 1000003u ^ splitmix64_hash(y_cm)) % 400;
  return h == 0 ? SlowPause::kStall : h == 1 ? SlowPause::kSlow : SlowPause::kNone;
}

}  // namespace lblcheck::test_plugins
