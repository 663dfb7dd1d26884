// Whose fault is a refused create(): the user's options, or the estimator's?
// An option the estimator does not know (a misspelt key, a bad value) is
// input the user must correct (exit 2); an estimator that refuses a valid
// layout whatever its options has a defect (or a capability limit) that a
// fuzz run or a sweep reports as a finding.
#pragma once

#include <functional>
#include <memory>

#include "transport/estimator_client.h"

namespace lblcheck {

// After create() refused `config` with the user's options: true when the
// same estimator opened without them (`open_without_options`) accepts it, so
// that the options are what it refused. False when that estimator also
// refuses, crashes, hangs or cannot be opened: then the options are not
// shown to be at fault.
bool options_were_refused(
    const std::function<std::unique_ptr<EstimatorClient>()>& open_without_options,
    const LblConfig& config);

}  // namespace lblcheck
