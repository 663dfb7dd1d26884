// Test plugin `float_time_gate`: drops a ping as a duplicate when its time
// is not later than the last one's, keeping the last time in a float (the
// embedded unit's time stamp was 32-bit). Right after power-up (t of a few
// seconds) that is harmless; after about 3 years of uptime (t = 1e8 s) a
// float resolves 8 s, so pings 2 s apart look like duplicates and most
// fixes are refused. Every fix it does make is the reference's.
#include "estimators/internal/fix_result.h"
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

class FloatTimeGate {
 public:
  static std::unique_ptr<FloatTimeGate> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<FloatTimeGate>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() {
    reference_.reset();
    has_last_ = false;
  }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    const float t_s = static_cast<float>(ping.t_s);  // THE DEFECT: 24-bit mantissa
    if (has_last_ && !(t_s > last_t_s_)) {
      lblcheck::estimators::decline(out, LBLCHECK_NO_FIX, "duplicate ping ignored");
      return;
    }
    has_last_ = true;
    last_t_s_ = t_s;
    reference_.reference_fix(ping, out);
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
  bool has_last_ = false;
  float last_t_s_ = 0.0F;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(FloatTimeGate, "float_time_gate")
