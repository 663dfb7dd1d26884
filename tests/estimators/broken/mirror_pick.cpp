// Test plugin `mirror_pick`: picks the wrong root of the two-circle
// intersection of beacons 1 and 2 when the vehicle is north of y = 70 m:
// the fix is then mirrored across the line through beacons 1 and 2 (y = 0
// in the paper's square, so (x, y) comes back as (x, -y)). Elsewhere the
// reference fix. The story: the root is chosen by comparing |y| with a
// hard-coded "array half-width" of 70 m left over from an older 140 m array.
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kWrongRootNorthOfM = 70.0;

class MirrorPick {
 public:
  static std::unique_ptr<MirrorPick> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<MirrorPick>();
    if (config.num_beacons < 2) {
      error = "mirror_pick needs at least 2 beacons";
      return nullptr;
    }
    self->a_x_m_ = config.beacons[0].x_m;
    self->a_y_m_ = config.beacons[0].y_m;
    self->b_x_m_ = config.beacons[1].x_m;
    self->b_y_m_ = config.beacons[1].y_m;
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (!out.valid || out.y_m <= kWrongRootNorthOfM) return;
    // THE DEFECT: the other root, i.e. the reflection across the baseline 1-2.
    const double dx = b_x_m_ - a_x_m_, dy = b_y_m_ - a_y_m_;
    const double len2 = dx * dx + dy * dy;
    if (len2 <= 0.0) return;
    const double t = ((out.x_m - a_x_m_) * dx + (out.y_m - a_y_m_) * dy) / len2;
    const double foot_x = a_x_m_ + t * dx, foot_y = a_y_m_ + t * dy;
    out.x_m = 2.0 * foot_x - out.x_m;
    out.y_m = 2.0 * foot_y - out.y_m;
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
  double a_x_m_ = 0.0, a_y_m_ = 0.0, b_x_m_ = 0.0, b_y_m_ = 0.0;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(MirrorPick, "mirror_pick")
