// The estimators that must pass the whole battery, one line each.
#include "lblcheck_test_plugins.h"
#include "lblcheck/conformance/gtest.h"

namespace lblcheck {
namespace {

EstimatorOptions in_process() {
  EstimatorOptions options;
  options.in_process = true;
  return options;
}

LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");
// The same estimator as a dlopen'ed plugin: the in-process transport adds nothing.
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(ReferencePluginInProcess, test_plugins::kReferencePlugin,
                                        in_process());
// The second careful least-squares estimator, written independently of it.
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(CarefulLmInProcess, test_plugins::kCarefulLm, in_process());

}  // namespace
}  // namespace lblcheck
