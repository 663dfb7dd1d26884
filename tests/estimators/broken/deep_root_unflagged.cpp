// Test plugin `deep_root_unflagged`: without a depth reading, beacons all
// at one depth leave two roots mirrored in their plane. This estimator
// always takes the one BELOW the beacons (its author's transponders hung
// from surface buoys, so "deeper than the beacons" was always right) and,
// believing the choice physical, raises no AMBIGUOUS flag. A vehicle
// above the beacons then gets a confident fix at the wrong root.
#include <cmath>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

class DeepRootUnflagged {
 public:
  static std::unique_ptr<DeepRootUnflagged> create(const lblcheck_config& config,
                                                   std::string& error) {
    auto self = std::make_unique<DeepRootUnflagged>();
    self->plane_z_m_ = config.beacons[0].z_m;
    for (uint32_t i = 1; i < config.num_beacons; ++i)
      self->one_plane_ =
          self->one_plane_ && std::fabs(config.beacons[i].z_m - self->plane_z_m_) < 1e-6;
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.status != LBLCHECK_OK || ping.has_depth != 0 || !one_plane_) return;
    if (out.z_m < plane_z_m_) out.z_m = 2.0 * plane_z_m_ - out.z_m;  // THE DEFECT: always deeper
    out.flags &= ~LBLCHECK_FLAG_AMBIGUOUS;                           // ... and "resolved"
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
  double plane_z_m_ = 0.0;
  bool one_plane_ = true;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(DeepRootUnflagged, "deep_root_unflagged")
