// Test plugin `surface_depth`: a correct horizontal fix whose z is copied
// from the dead-reckoning prior's z, which is 0 (the surface) when the ping
// carries no prior: the position record was filled field by field and the
// depth-sensor branch was lost in a refactor. x and y are right everywhere,
// so a harness judging only the horizontal error passes it.
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

class SurfaceDepth {
 public:
  static std::unique_ptr<SurfaceDepth> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<SurfaceDepth>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.status != LBLCHECK_OK) return;
    out.z_m = ping.has_prior != 0 ? ping.prior_z_m : 0.0;  // THE DEFECT
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(SurfaceDepth, "surface_depth")
