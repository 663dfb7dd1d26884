#include "sweep/create_failure.h"

#include "core/errors.h"
#include "transport/option_blame.h"

namespace lblcheck::sweep {
namespace {

CreateFailure blame(const EstimatorSetupFailure& e, const LblConfig& config,
                    const ClientFactory& open_without_options) {
  const std::string layout = std::to_string(config.beacons.size()) + "-beacon layout";
  switch (e.kind()) {
    case EstimatorSetupFailure::Kind::kCrashed:
      return {Verdict::kCrash, "create() crashed for the scenario's " + layout + ": " + e.what()};
    case EstimatorSetupFailure::Kind::kTimedOut:
      return {Verdict::kTimeout,
              "create() did not answer for the scenario's " + layout + ": " + e.what()};
    case EstimatorSetupFailure::Kind::kRefused:
      break;
  }
  if (open_without_options && options_were_refused(open_without_options, config)) {
    throw InputError::option("estimator_options",
                             std::string(e.what()) +
                                 " (the estimator accepts the scenario's layout without its "
                                 "create() options: check their names and values)");
  }
  return {Verdict::kInvalid,
          "refused the configuration (the scenario's " + layout + "): " + e.what()};
}

}  // namespace

std::optional<CreateFailure> configure_workers(
    std::vector<std::unique_ptr<EstimatorClient>>& clients, const LblConfig& config,
    const ClientFactory& open_without_options) {
  for (auto& client : clients) {
    try {
      client->configure(config);
    } catch (const EstimatorSetupFailure& e) {
      return blame(e, config, open_without_options);
    }
  }
  return std::nullopt;
}

FixOutcome create_failure_outcome(const CreateFailure& failure) {
  FixOutcome out;
  out.kind = failure.verdict == Verdict::kCrash     ? FixKind::kCrash
             : failure.verdict == Verdict::kTimeout ? FixKind::kTimeout
                                                    : FixKind::kError;
  out.reason = failure.reason;
  return out;
}

}  // namespace lblcheck::sweep
