// Test plugin `abi_missing_function`: a table of the right size and version
// whose fix pointer is NULL.
#include "lblcheck/estimator_abi.h"

namespace {
lblcheck_estimator* create(const lblcheck_config*, char*, size_t) {
  return nullptr;
}
void reset(lblcheck_estimator*) {}
void destroy(lblcheck_estimator*) {}
}  // namespace

extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) {
  static const lblcheck_estimator_api kTable = {sizeof(lblcheck_estimator_api),
                                                LBLCHECK_ABI_VERSION,
                                                "missing_function",
                                                "0",
                                                &create,
                                                &reset,
                                                nullptr,
                                                &destroy};
  return &kTable;
}
