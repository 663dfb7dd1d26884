// Test plugin `crash_in_create_5plus`: a real segfault in create() for any
// layout of 5 or more beacons; with up to 4 it is the reference. The story:
// the prototype array had four transponders, and their calibration (a depth
// offset per beacon) lives in a fixed table of four slots. calibration_for()
// returns nullptr for a beacon it has no slot for, as documented, but
// create() writes each beacon's offset through it without checking: beacon
// index 4 writes through a null pointer. The layout is valid (the ABI allows
// 16 beacons, and the plugin declares no smaller limit): the fault is the
// estimator's, and a sweep must say so rather than call the input bad.
#include <array>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

struct CalibrationSlot {
  double depth_offset_m = 0.0;
};

std::array<CalibrationSlot, 4> g_calibration;  // one slot per prototype transponder

// nullptr when the beacon has no calibration slot.
CalibrationSlot* calibration_for(uint32_t beacon) {
  return beacon < g_calibration.size() ? &g_calibration[beacon] : nullptr;
}

class CrashInCreate5Plus {
 public:
  static std::unique_ptr<CrashInCreate5Plus> create(const lblcheck_config& config,
                                                    std::string& error) {
    for (uint32_t b = 0; b < config.num_beacons; ++b) {
      // volatile: the compiler may not prove the pointer null and replace the
      // write with a trap of its own; the crash stays a plain SIGSEGV.
      CalibrationSlot* volatile slot = calibration_for(b);
      slot->depth_offset_m = 0.0;  // THE DEFECT: no check for "no slot"
    }
    auto self = std::make_unique<CrashInCreate5Plus>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) { reference_.reference_fix(ping, out); }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(CrashInCreate5Plus, "crash_in_create_5plus")
