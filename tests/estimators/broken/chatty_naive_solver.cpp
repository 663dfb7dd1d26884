// Test plugin `chatty_naive_solver`: a plain least-squares solver that
// reports how it converged on every fix ("converged in 6 iterations") and
// never checks the replies for consistency: its residual gate compares the
// RMS in metres with a threshold that was meant in millimetres (1e6). One
// late reply (a multipath trigger) then pulls the fix tens of metres off,
// silently but for its chatty reason text, which a harness must not take
// for a warning: only the OUTLIER flag says that.
#include <cstdio>
#include <cstring>

#include "estimators/internal/fix_result.h"
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr const char* kResidualGateMm = "1e6";

class ChattyNaiveSolver {
 public:
  static std::unique_ptr<ChattyNaiveSolver> create(const lblcheck_config& config,
                                                   std::string& error) {
    auto self = std::make_unique<ChattyNaiveSolver>();
    lblcheck_config altered = config;
    if (altered.num_options < LBLCHECK_MAX_OPTIONS) {
      lblcheck_option& option = altered.options[altered.num_options++];
      std::strcpy(option.key, "outlier_rms_m");
      std::strcpy(option.value, kResidualGateMm);  // THE DEFECT: mm read as m
    }
    if (!self->reference_.open(altered, error)) return nullptr;
    return self;
  }
  void reset() { iterations_ = 5; }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.status != LBLCHECK_OK) return;
    iterations_ = iterations_ % 7 + 3;
    char text[64];
    std::snprintf(text, sizeof text, "converged in %d iterations", iterations_);
    lblcheck::estimators::set_reason(out, text);
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
  int iterations_ = 5;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(ChattyNaiveSolver, "chatty_naive_solver")
