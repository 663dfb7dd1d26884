// Test plugin `nan_on_diagonal`: returns status OK and valid = 1 with NaN x
// and y when the fix lies within the band |x - y| < 0.5 m (the diagonal
// through beacons 1 and 3 of the paper's square, centre (50, 50) included).
// Elsewhere the reference fix. The story: an angle computed as
// atan2 of a difference that underflows to 0/0 on the diagonal.
#include <cmath>
#include <limits>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kBandHalfWidthM = 0.5;

class NanOnDiagonal {
 public:
  static std::unique_ptr<NanOnDiagonal> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<NanOnDiagonal>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.valid && std::fabs(out.x_m - out.y_m) < kBandHalfWidthM) {
      out.x_m = out.y_m = std::numeric_limits<double>::quiet_NaN();  // THE DEFECT
    }
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(NanOnDiagonal, "nan_on_diagonal")
