// Test plugin `abi_null_table`: the entry symbol exists but returns NULL, as
// a plugin does when it refuses the host's ABI version.
#include "lblcheck/estimator_abi.h"

extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) {
  return nullptr;
}
