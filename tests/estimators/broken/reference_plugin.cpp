// Test plugin `reference_plugin`: the control. builtin:reference packaged as
// a shared-library plugin, so that tests can check that a dlopen'ed (or
// isolated, exec'ed, ...) estimator gives the same fixes as the builtin.
#include "estimators/builtin_registry.h"
#include "lblcheck/estimator_abi.h"

extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) {
  return lblcheck::find_builtin("reference");
}
