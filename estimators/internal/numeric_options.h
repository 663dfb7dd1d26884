// The key=value options of the built-in estimators. Every key must be one
// the estimator knows (a misspelt key silently falling back to its default
// would make a user believe they changed something), every value a finite
// number inside the documented range.
#pragma once

#include <span>
#include <string>

#include "lblcheck/estimator_abi.h"

namespace lblcheck::estimators {

struct NumericOption {
  const char* key;
  double default_value;
  double min_value;  // inclusive
  double max_value;  // inclusive
};

// Reads config.options against `known`; values[i] receives option known[i]
// (its default when not given). Returns an empty string on success,
// otherwise the reason, naming the offending key (and, for an unknown key,
// the keys that are known).
std::string parse_numeric_options(const lblcheck_config& config,
                                  std::span<const NumericOption> known, std::span<double> values);

}  // namespace lblcheck::estimators
