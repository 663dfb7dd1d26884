// Test plugin `prior_picks_root`: intersects the range circles of beacons 1
// and 2 and, when the ping carries a dead-reckoning prior, takes the root
// nearer the prior without asking the other beacons, which would tell the
// roots apart at once. Dead reckoning that has drifted past the baseline
// (or a prior at the mirror root) then gives a confident fix mirrored across
// the line through beacons 1 and 2. Without a prior: the reference fix.
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

class PriorPicksRoot {
 public:
  static std::unique_ptr<PriorPicksRoot> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<PriorPicksRoot>();
    if (config.num_beacons < 2) {
      error = "prior_picks_root needs at least 2 beacons";
      return nullptr;
    }
    self->a_ = config.beacons[0];
    self->b_ = config.beacons[1];
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.status != LBLCHECK_OK || ping.has_prior == 0) return;
    // The other root of the two circles: the reflection across line a-b.
    const double dx = b_.x_m - a_.x_m, dy = b_.y_m - a_.y_m;
    const double len2 = dx * dx + dy * dy;
    if (len2 <= 0.0) return;
    const double t = ((out.x_m - a_.x_m) * dx + (out.y_m - a_.y_m) * dy) / len2;
    const double other_x = 2.0 * (a_.x_m + t * dx) - out.x_m;
    const double other_y = 2.0 * (a_.y_m + t * dy) - out.y_m;
    const auto d2 = [&](double x, double y) {
      return (x - ping.prior_x_m) * (x - ping.prior_x_m) +
             (y - ping.prior_y_m) * (y - ping.prior_y_m);
    };
    if (d2(other_x, other_y) < d2(out.x_m, out.y_m)) {  // THE DEFECT: the prior outvotes beacons 3+
      out.x_m = other_x;
      out.y_m = other_y;
    }
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
  lblcheck_beacon a_{}, b_{};
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(PriorPicksRoot, "prior_picks_root")
