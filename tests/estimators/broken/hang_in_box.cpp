// Test plugin `hang_in_box`: never returns (sleeps forever) when the fix
// lies in the box x in [60, 64] m, y in [30, 34] m (config frame, any
// depth). Elsewhere it returns the reference fix. The story: a retry loop
// waiting for a "better" geometry that never comes. It sleeps rather than
// spins so that a test of the hang does not burn a shared CPU.
#include <unistd.h>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kBoxX0M = 60.0, kBoxX1M = 64.0, kBoxY0M = 30.0, kBoxY1M = 34.0;

class HangInBox {
 public:
  static std::unique_ptr<HangInBox> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<HangInBox>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    const bool in_box = out.valid && out.x_m >= kBoxX0M && out.x_m <= kBoxX1M &&
                        out.y_m >= kBoxY0M && out.y_m <= kBoxY1M;
    while (in_box) sleep(3600);  // THE DEFECT: hangs
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(HangInBox, "hang_in_box")
