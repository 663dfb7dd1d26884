// Estimator options that load a plugin into the test's own process (no
// isolated host), for tests about what the plugin returns, not the transport.
#pragma once

#include "transport/estimator_client.h"

namespace lblcheck::test_support {

inline EstimatorOptions in_process() {
  EstimatorOptions options;
  options.in_process = true;
  return options;
}

}  // namespace lblcheck::test_support
