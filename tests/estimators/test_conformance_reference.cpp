// The estimators that must pass the whole battery, one line each.
#include "lblcheck/conformance/gtest.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/in_process_options.h"

namespace lblcheck {
namespace {

using test_support::in_process;

LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");
// The same estimator as a dlopen'ed plugin: the in-process transport adds nothing.
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(ReferencePluginInProcess, test_plugins::kReferencePlugin,
                                        in_process());
// The second careful least-squares estimator, written independently of it.
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(CarefulLmInProcess, test_plugins::kCarefulLm, in_process());

}  // namespace
}  // namespace lblcheck
