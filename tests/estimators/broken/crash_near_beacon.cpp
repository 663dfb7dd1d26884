// Test plugin `crash_near_beacon`: a real segfault (a write through a null
// pointer) whenever the fix lies within 3 m horizontally of beacon 1 (the
// first beacon of the config; (0, 0) in the paper's square). Elsewhere it
// returns the reference fix. The story: a "near-beacon" special case indexes
// a lookup table that is only allocated for the other beacons.
#include <cmath>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kCrashRadiusM = 3.0;
int* volatile g_near_beacon_table = nullptr;  // volatile: the compiler cannot see it is null

class CrashNearBeacon {
 public:
  static std::unique_ptr<CrashNearBeacon> create(const lblcheck_config& config,
                                                 std::string& error) {
    auto self = std::make_unique<CrashNearBeacon>();
    self->beacon1_x_m_ = config.beacons[0].x_m;
    self->beacon1_y_m_ = config.beacons[0].y_m;
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.valid && std::hypot(out.x_m - beacon1_x_m_, out.y_m - beacon1_y_m_) < kCrashRadiusM)
      g_near_beacon_table[0] = 1;  // THE DEFECT: segfault
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
  double beacon1_x_m_ = 0.0, beacon1_y_m_ = 0.0;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(CrashNearBeacon, "crash_near_beacon")
