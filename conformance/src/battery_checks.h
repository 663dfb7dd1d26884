// Internal to the battery: builds its list of checks (battery_checks.cpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "lblcheck/conformance/battery.h"

namespace lblcheck::conformance {

std::vector<Check> make_conformance_checks();

// A check's verdict with what it saw.
inline CheckResult pass(std::string detail) {
  return {true, std::move(detail)};
}
inline CheckResult fail(std::string detail) {
  return {false, std::move(detail)};
}

}  // namespace lblcheck::conformance
