// Test plugin `abi_no_entry`: a loadable shared library that exports no
// lblcheck_estimator_entry (a file that is not an lblcheck plugin).
#include "lblcheck/estimator_abi.h"

extern "C" LBLCHECK_EXPORT int lblcheck_something_else(void) {
  return 42;
}
