// Internal to the battery: builds its list of checks (conformance_checks.cpp).
#pragma once

#include <vector>

#include "tests/estimators/conformance_battery.h"

namespace lblcheck::conformance {

std::vector<Check> make_conformance_checks();

}  // namespace lblcheck::conformance
