// Before a fuzz or conformance run: an estimator option the estimator
// refuses is bad input (exit 2), as in a sweep, not a failure of every case.
#pragma once

#include <string>

#include "transport/estimator_client.h"

namespace lblcheck::conformance {

// Configures `client` once with the nominal case's layout (the paper's
// square). Throws InputError when create() refuses it with the user's
// options but accepts it without them. Returns quietly otherwise: a refusal
// without options, a crash or a hang in create() are the estimator's, and
// the run's cases find and report them.
void check_estimator_options(const std::string& spec, const EstimatorOptions& options,
                             EstimatorClient& client);

}  // namespace lblcheck::conformance
