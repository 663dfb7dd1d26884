// Test plugin `placeholder_covariance`: the reference fix, with the
// covariance left at the placeholder written during bring-up: 1 mm^2 on
// the diagonal whatever the geometry and the noise. Positions are right;
// the covariance claims far more certainty than the replies allow (below
// the Cramer-Rao bound), which a navigation filter fusing it would trust.
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kPlaceholderVarianceM2 = 1e-6;

class PlaceholderCovariance {
 public:
  static std::unique_ptr<PlaceholderCovariance> create(const lblcheck_config& config,
                                                       std::string& error) {
    auto self = std::make_unique<PlaceholderCovariance>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.status != LBLCHECK_OK) return;
    out.has_covariance = 1;
    for (int i = 0; i < 9; ++i) out.covariance[i] = i % 4 == 0 ? kPlaceholderVarianceM2 : 0.0;
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(PlaceholderCovariance, "placeholder_covariance")
