// Test plugin `sticky_gate`: after two pings in a row without a fix it
// "protects" itself from wild fixes with an innovation gate around the last
// good position (5 m), and never re-initialises: the gate only opens for a
// fix near that stale position. A vehicle that moved on during the dropout
// (1.5 m/s over a few 2 s pings) is never fixed again until reset().
#include <cmath>

#include "estimators/internal/fix_result.h"
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr int kMissesBeforeGating = 2;
constexpr double kGateM = 5.0;

class StickyGate {
 public:
  static std::unique_ptr<StickyGate> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<StickyGate>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() {
    reference_.reset();
    misses_ = 0;
    has_good_ = false;
    gating_ = false;
  }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.status != LBLCHECK_OK) {
      if (++misses_ >= kMissesBeforeGating && has_good_) gating_ = true;
      return;
    }
    if (gating_ && std::hypot(out.x_m - good_x_m_, out.y_m - good_y_m_) > kGateM) {
      // THE DEFECT: the gate is centred on a position that is never updated.
      lblcheck::estimators::decline(out, LBLCHECK_NO_FIX, "innovation gate: fix rejected");
      return;
    }
    misses_ = 0;
    has_good_ = true;
    if (!gating_) good_x_m_ = out.x_m, good_y_m_ = out.y_m;
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
  int misses_ = 0;
  bool has_good_ = false, gating_ = false;
  double good_x_m_ = 0.0, good_y_m_ = 0.0;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(StickyGate, "sticky_gate")
