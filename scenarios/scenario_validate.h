// Range and consistency checks on a whole scenario, whether it was read from
// a file (errors then point at the field's line) or built in code.
#pragma once

#include "scenarios/field_locations.h"
#include "scenarios/scenario.h"

namespace lblcheck {

// Throws InputError naming `locations.where(field)`, the field path and the fix.
void validate_scenario(const Scenario& scenario, const FieldLocations& locations);

// Limits that keep a scenario's work bounded (documented in docs/scenario-format.md).
inline constexpr int kMaxBounces = 1000;
inline constexpr long long kMaxGridPoints = 10'000'000;

}  // namespace lblcheck
