// Test plugin `slow_with_pauses`: correct (the reference's fixes), but slow
// and uneven, like an estimator on a busy vehicle computer: every fix sleeps
// 2 ms; about one in 400 takes 10 times that, and about one in 400 stalls
// for 200 ms (a stop-the-world collection, a page fault on a loaded disk),
// a hundred times its usual latency. Which fixes are slow is a function of
// the fix's position alone (pause_kind()), so a test knows them in advance.
// It sleeps rather than spins, as such stalls do. The control for the
// adaptive fix deadline: none of its fixes may be called TIMEOUT under the
// default 1 s cap, and only its 200 ms stalls under a cap shorter than them.
#include <time.h>

#include <cmath>
#include <cstdint>

#include "tests/estimators/broken/slow_with_pauses.h"
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

void sleep_for_s(double seconds) {
  timespec t{static_cast<time_t>(seconds), static_cast<long>(std::fmod(seconds, 1.0) * 1e9)};
  while (nanosleep(&t, &t) != 0) {
  }
}

class SlowWithPauses {
 public:
  static std::unique_ptr<SlowWithPauses> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<SlowWithPauses>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    using lblcheck::test_plugins::SlowPause;
    const SlowPause kind =
        out.valid ? lblcheck::test_plugins::pause_kind(out.x_m, out.y_m) : SlowPause::kNone;
    sleep_for_s(kind == SlowPause::kStall  ? lblcheck::test_plugins::kStall_s
                : kind == SlowPause::kSlow ? lblcheck::test_plugins::kSlow_s
                                           : lblcheck::test_plugins::kUsual_s);
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(SlowWithPauses, "slow_with_pauses")
