// Options structs validate themselves (Ceres style): validate() returns ""
// or "field: what is wrong", naming the struct's member, never a CLI flag.
// This turns such a problem into the InputError the library throws.
#pragma once

#include <string>

#include "core/errors.h"

namespace lblcheck {

// "spacing_m: must be > 0" -> InputError::option("spacing_m", "must be > 0").
inline InputError option_problem_error(const std::string& problem) {
  const size_t colon = problem.find(": ");
  if (colon == std::string::npos || problem.find(' ') < colon)
    return InputError::option("options", problem);
  return InputError::option(problem.substr(0, colon), problem.substr(colon + 2));
}

// Throws option_problem_error(problem) unless `problem` is empty.
inline void require_no_problem(const std::string& problem) {
  if (!problem.empty()) throw option_problem_error(problem);
}

}  // namespace lblcheck
