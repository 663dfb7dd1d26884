// Test plugin `hang_in_reset`: reset() never returns; create() and fix() are
// the reference estimator's. The story: reset() waits for a background
// history flush to finish, but the flush is only ever started by a fix, so
// the wait before the first fix of a track never ends. It sleeps rather than
// spins so that a test of the hang does not burn a shared CPU.
#include <unistd.h>

#include <atomic>

#include "tests/estimators/broken/wrapped_estimator.h"

namespace {

class HangInReset : public lblcheck::test_plugins::WrappedEstimator<HangInReset> {
 public:
  void reset() {
    reference_.reset();
    while (!flush_done_.load()) sleep(1);  // THE DEFECT: nobody ever sets it
  }

 private:
  std::atomic<bool> flush_done_{false};
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(HangInReset, "hang_in_reset")
