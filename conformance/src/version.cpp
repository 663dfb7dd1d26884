// The version of the build (core/build_version.h).
#include "core/build_version.h"
#include "lblcheck/conformance/conform.h"

namespace lblcheck::conformance {

const char* lblcheck_version() {
  return build_version();
}

}  // namespace lblcheck::conformance
