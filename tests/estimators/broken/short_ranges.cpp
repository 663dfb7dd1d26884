// Test plugin `short_ranges`: subtracts a hard-coded 0.4 ms "transponder
// latency" from every reply on top of the configured turnaround, so every
// range is about 0.3 m short and every fix is off by a few tenths of a
// metre, everywhere. One defect: a harness should report it once, not once
// per place it shows.
#include <cmath>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kExtraLatencyS = 0.0004;

class ShortRanges {
 public:
  static std::unique_ptr<ShortRanges> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<ShortRanges>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    lblcheck_ping shortened = ping;
    for (uint32_t i = 0; i < ping.num_beacons; ++i) {
      if (std::isfinite(shortened.twtt_s[i])) shortened.twtt_s[i] -= kExtraLatencyS;  // THE DEFECT
    }
    reference_.reference_fix(shortened, out);
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(ShortRanges, "short_ranges")
