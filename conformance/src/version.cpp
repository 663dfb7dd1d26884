// The version of the build (from the top CMakeLists.txt's project()).
#include "lblcheck/conformance/conform.h"

namespace lblcheck::conformance {

const char* lblcheck_version() {
  return LBLCHECK_VERSION;
}

}  // namespace lblcheck::conformance
