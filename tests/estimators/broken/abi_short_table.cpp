// Test plugin `abi_short_table`: a table whose struct_size (8 bytes) covers
// only its size and version fields: the host must not read the function
// pointers it claims not to have.
#include "lblcheck/estimator_abi.h"

extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) {
  static const lblcheck_estimator_api kTable = {
      8, LBLCHECK_ABI_VERSION, "short", "0", nullptr, nullptr, nullptr, nullptr};
  return &kTable;
}
