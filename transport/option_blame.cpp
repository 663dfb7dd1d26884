#include "transport/option_blame.h"

namespace lblcheck {

bool options_were_refused(
    const std::function<std::unique_ptr<EstimatorClient>()>& open_without_options,
    const LblConfig& config) {
  try {
    const std::unique_ptr<EstimatorClient> plain = open_without_options();
    plain->configure(config);
    return true;
  } catch (const SetupError&) {
    return false;
  }
}

}  // namespace lblcheck
