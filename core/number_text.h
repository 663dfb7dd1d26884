// Numbers in messages and plain-text files: up to 9 significant digits
// ("%.9g"), enough to tell a value apart from its neighbours without the
// noise of a full round trip ("1497.14286", "0.008", "1e-06").
#pragma once

#include <cstdio>
#include <string>

namespace lblcheck {

inline std::string format_g9(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// A duration in messages: "0.5 s", "10 s" ("%g": six significant digits).
inline std::string seconds_text(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", seconds);
  return buf;
}

}  // namespace lblcheck
