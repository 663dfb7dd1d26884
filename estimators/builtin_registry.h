// The built-in estimators, by name (the NAME of `builtin:NAME`). Each is a
// real lblcheck_estimator_api table, used through the same C ABI as a
// third-party plugin.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lblcheck/estimator_abi.h"

namespace lblcheck {

// The table of a built-in estimator, or nullptr when no builtin has that name.
const lblcheck_estimator_api* find_builtin(std::string_view name);

// Names of every built-in estimator, sorted.
std::vector<std::string> builtin_names();

}  // namespace lblcheck
