// The ABI tables of the built-in estimators (one .cpp each). The registry
// (builtin_registry.h) is the way in; this header only wires it up.
#pragma once

#include "lblcheck/estimator_abi.h"

namespace lblcheck::estimators {

const lblcheck_estimator_api* reference_estimator_api();
const lblcheck_estimator_api* paper_like_estimator_api();

}  // namespace lblcheck::estimators
