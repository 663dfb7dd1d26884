// Test plugin `fork_then_crash`: create() forks a helper that keeps every
// descriptor of its parent open (it sleeps forever), then the first fix
// segfaults (a write through a null pointer). The story: a watchdog process
// started with fork() but without exec(), holding the host's output pipe.
// The host's death must be a CRASH at once, not a TIMEOUT after the deadline
// (the pipe never reaches end-of-file while the helper lives).
#include <unistd.h>

#include "tests/estimators/broken/wrapped_estimator.h"

namespace {

int* volatile g_solver_state = nullptr;  // volatile: the compiler cannot see it is null

class ForkThenCrash : public lblcheck::test_plugins::WrappedEstimator<ForkThenCrash> {
 public:
  bool created(const lblcheck_config&) {
    if (fork() == 0) {
      for (;;) sleep(3600);
    }
    return true;
  }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    g_solver_state[0] = 1;  // THE DEFECT: segfault
  }
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(ForkThenCrash, "fork_then_crash")
