// Test plugin `print_at_load`: a static constructor prints a banner to
// stdout when the library is loaded, before anyone calls it; otherwise the
// reference estimator. The story: a vendor library announcing its version.
// Printed into the protocol stream, it would break the handshake.
#include <cstdio>

#include "tests/estimators/broken/wrapped_estimator.h"

namespace {

struct Banner {
  Banner() {
    std::printf("AcmeNav solver 3.1 loaded (c) Acme\n");  // THE DEFECT: stdout at load time
    std::fflush(stdout);
  }
};
const Banner g_banner;

class PrintAtLoad : public lblcheck::test_plugins::WrappedEstimator<PrintAtLoad> {};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(PrintAtLoad, "print_at_load")
