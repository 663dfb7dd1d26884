// Test plugin `hardcoded_sound_speed`: ignores the configured sound speed
// and converts reply times with 1500 m/s, and (like many embedded units)
// has no range-consistency check. With the paper's 1535 m/s every range is
// 2.3 % short: the fix is wrong by up to ~3 m everywhere EXCEPT where the
// errors cancel by symmetry — the centre of the square (50, 50) — which is
// why a check at the centre alone does not catch it.
#include <cstring>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kHardcodedSoundSpeedMps = 1500.0;

class HardcodedSoundSpeed {
 public:
  static std::unique_ptr<HardcodedSoundSpeed> create(const lblcheck_config& config,
                                                     std::string& error) {
    auto self = std::make_unique<HardcodedSoundSpeed>();
    lblcheck_config altered = config;
    altered.sound_speed_mps = kHardcodedSoundSpeedMps;  // THE DEFECT
    // No consistency check: the wrong ranges give wrong fixes, not refusals.
    if (altered.num_options < LBLCHECK_MAX_OPTIONS) {
      lblcheck_option& option = altered.options[altered.num_options++];
      std::strcpy(option.key, "outlier_rms_m");
      std::strcpy(option.value, "1e6");
    }
    if (!self->reference_.open(altered, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) { reference_.reference_fix(ping, out); }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(HardcodedSoundSpeed, "hardcoded_sound_speed")
