// Internal to the battery: builds its list of checks (battery_checks.cpp).
#pragma once

#include <vector>

#include "lblcheck/conformance/battery.h"

namespace lblcheck::conformance {

std::vector<Check> make_conformance_checks();

}  // namespace lblcheck::conformance
