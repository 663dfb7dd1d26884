// The estimators that must pass the whole battery, one line each.
#include "lblcheck_test_plugins.h"
#include "tests/estimators/conformance.h"

namespace lblcheck {
namespace {

EstimatorOptions in_process() {
  EstimatorOptions options;
  options.in_process = true;
  return options;
}

EstimatorOptions stall_detector_off() {
  EstimatorOptions options;
  options.options = {{"stall_threshold_m", "0"}};
  return options;
}

LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");
// The same estimator as a dlopen'ed plugin: the in-process transport adds nothing.
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(ReferencePluginInProcess, test_plugins::kReferencePlugin,
                                        in_process());
// paper-like with its defect switched off passes everything.
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(PaperLikeWithoutStallDetector, "builtin:paper-like",
                                        stall_detector_off());

}  // namespace
}  // namespace lblcheck
