// Test plugin `crash_in_reset`: a real segfault (a write through a null
// pointer) in reset(); create() and fix() are the reference estimator's.
// The story: reset() clears a per-track history table that is only
// allocated once a track has started, and a sweep resets before every cell.
// A harness that restarts the crashed estimator quietly would report every
// cell as a pass.
#include "tests/estimators/broken/wrapped_estimator.h"

namespace {

int* volatile g_track_history = nullptr;  // volatile: the compiler cannot see it is null

class CrashInReset : public lblcheck::test_plugins::WrappedEstimator<CrashInReset> {
 public:
  void reset() {
    reference_.reset();
    g_track_history[0] = 0;  // THE DEFECT: segfault
  }
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(CrashInReset, "crash_in_reset")
