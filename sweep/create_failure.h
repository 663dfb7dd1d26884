// A sweep whose estimator cannot be created for the scenario's layout. The
// layout passed the scenario's validation, so when create() crashes, hangs
// or refuses it, that is the estimator's fault wherever the vehicle is: the
// sweep goes on, every cell carries the failure's verdict attributed
// ESTIMATOR_DEFECT (one region over the whole area), and the report says
// why. Only an option the estimator refuses is the user's (exit 2).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ping.h"
#include "sweep/verdict.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {

// Opens a fresh client for one worker (called once per worker, on the calling thread).
using ClientFactory = std::function<std::unique_ptr<EstimatorClient>()>;

struct CreateFailure {
  Verdict verdict = Verdict::kCrash;  // CRASH, TIMEOUT, or INVALID for a refusal
  std::string reason;  // "create() crashed for ...", "refused the configuration: ..."
};

// Configures every client with `config`. Returns the first create() failure,
// after which no client is configured further. Throws InputError when the
// failure is a refusal and `open_without_options` (when set) opens an
// estimator that accepts the layout: the options are at fault. Other setup
// errors (SetupError) propagate.
std::optional<CreateFailure> configure_workers(
    std::vector<std::unique_ptr<EstimatorClient>>& clients, const LblConfig& config,
    const ClientFactory& open_without_options);

// The outcome every cell is given instead of a fix.
FixOutcome create_failure_outcome(const CreateFailure& failure);

}  // namespace lblcheck::sweep
