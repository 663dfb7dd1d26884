#include "lblcheck/conformance/option_check.h"

#include "lblcheck/conformance/cases.h"
#include "lblcheck/conformance/genome.h"
#include "transport/option_blame.h"

namespace lblcheck::conformance {

void check_estimator_options(const std::string& spec, const EstimatorOptions& options,
                             EstimatorClient& client) {
  if (options.options.empty()) return;
  const LblConfig nominal = build_case(nominal_genome()).config;
  try {
    client.configure(nominal);
  } catch (const EstimatorSetupFailure& e) {
    if (e.kind() != EstimatorSetupFailure::Kind::kRefused) return;
    EstimatorOptions plain = options;
    plain.options.clear();
    if (!options_were_refused([&] { return open_estimator(spec, plain); }, nominal)) return;
    throw InputError::option("estimator_options",
                             std::string(e.what()) +
                                 " (the estimator accepts the nominal layout without its "
                                 "create() options: check their names and values)");
  }
}

}  // namespace lblcheck::conformance
