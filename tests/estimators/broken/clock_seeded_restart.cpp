// Test plugin `clock_seeded_restart`: the fixes are the reference's, nudged
// by up to a micrometre in a direction drawn from a generator seeded by the
// steady clock, so the same ping gives a different fix from one run to the
// next. Every fix is still far inside any tolerance (each cell PASSES), so
// one sweep cannot see it; two copies of one shard of a sharded sweep can.
// The story: a multistart polish that "escapes flat valleys" restarts from a
// jittered guess; the generator was meant to be seeded from the ping (as
// everything else in a navigation filter is), and was seeded from the clock.
#include <chrono>
#include <cmath>
#include <random>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kJitterM = 1e-6;

class ClockSeededRestart {
 public:
  static std::unique_ptr<ClockSeededRestart> create(const lblcheck_config& config,
                                                    std::string& error) {
    auto self = std::make_unique<ClockSeededRestart>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (!out.valid) return;
    // THE DEFECT: the restart's generator is seeded from the clock, not the ping.
    std::mt19937_64 restart(
        static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
    const double angle = std::uniform_real_distribution<double>(0.0, 6.283185307179586)(restart);
    out.x_m += kJitterM * std::cos(angle);
    out.y_m += kJitterM * std::sin(angle);
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(ClockSeededRestart, "clock_seeded_restart")
