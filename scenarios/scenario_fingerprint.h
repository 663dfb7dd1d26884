// A scenario's identity in results: a stable hash of its canonical content
// (scenario_to_yaml: every field that shapes a result, in one fixed order
// and number format), so that two runs on the same scenario name the same
// fingerprint whatever file it was read from or how that file was laid out.
#pragma once

#include <string>

#include "scenarios/scenario.h"

namespace lblcheck {

// "fnv1a64:" and 16 hex digits.
std::string scenario_fingerprint(const Scenario& scenario);

}  // namespace lblcheck
