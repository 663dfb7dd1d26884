// Test plugin `slow_fix`: every valid fix takes at least 50 ms of wall time
// (CPU time, busy), whatever the machine; the fixes themselves are the
// reference's. The story: the fix is "polished" by re-evaluating the range
// residuals until they stop improving, within a time budget meant as an
// upper bound for a 1 Hz navigation loop. The loop's exit should be
// `converged || out_of_budget`; it was written `&&`, so a fix that converges
// at once (every exact one) still spends the whole budget. On a vehicle with
// a 100 ms cycle and other work to do, that is a missed deadline.
#include <chrono>
#include <cmath>
#include <vector>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr auto kPolishBudget = std::chrono::milliseconds(50);
constexpr double kImprovementM2 = 1e-12;

struct BeaconPos {
  double x_m, y_m, z_m;
};

class SlowFix {
 public:
  static std::unique_ptr<SlowFix> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<SlowFix>();
    for (uint32_t b = 0; b < config.num_beacons; ++b)
      self->beacons_.push_back(
          {config.beacons[b].x_m, config.beacons[b].y_m, config.beacons[b].z_m});
    self->sound_speed_mps_ = config.sound_speed_mps;
    self->turnaround_s_ = config.turnaround_s;
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (!out.valid) return;
    const auto start = std::chrono::steady_clock::now();
    double previous = INFINITY;
    for (;;) {
      const double residual = squared_residual_m2(ping, out);
      const bool converged = std::fabs(previous - residual) < kImprovementM2;
      const bool out_of_budget = std::chrono::steady_clock::now() - start >= kPolishBudget;
      if (converged && out_of_budget) break;  // THE DEFECT: `&&` where `||` was meant
      previous = residual;
    }
  }

 private:
  double squared_residual_m2(const lblcheck_ping& ping, const lblcheck_fix& at) const {
    double sum = 0.0;
    for (size_t b = 0; b < beacons_.size(); ++b) {
      if (!std::isfinite(ping.twtt_s[b])) continue;
      const double range_m = 0.5 * sound_speed_mps_ * (ping.twtt_s[b] - turnaround_s_);
      const double d =
          std::hypot(at.x_m - beacons_[b].x_m, at.y_m - beacons_[b].y_m, at.z_m - beacons_[b].z_m);
      sum += (d - range_m) * (d - range_m);
    }
    return sum;
  }

  lblcheck::test_plugins::WrappedReference reference_;
  std::vector<BeaconPos> beacons_;
  double sound_speed_mps_ = 1500.0, turnaround_s_ = 0.0;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(SlowFix, "slow_fix")
