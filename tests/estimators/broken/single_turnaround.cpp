// Test plugin `single_turnaround`: recompiled against the header that gives
// each beacon its own turnaround delay, but its range conversion still takes
// the one delay it always read (config.turnaround_s): the table declares the
// new config size, so the host rightly tells it each beacon's delay and does
// not correct its replies. Every reply from a transponder whose delay differs
// from the scenario-wide one is ranged long or short by
// c (delay - turnaround_s) / 2 (7.7 m for 10 ms at 1535 m/s).
//
// Where it shows: only in layouts whose transponders differ. With one delay
// for all (the paper's, every earlier battery check) it is builtin:reference.
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

class SingleTurnaround {
 public:
  static std::unique_ptr<SingleTurnaround> create(const lblcheck_config& config,
                                                  std::string& error) {
    auto self = std::make_unique<SingleTurnaround>();
    lblcheck_config ranged = config;
    for (double& delay_s : ranged.beacon_turnaround_s) delay_s = config.turnaround_s;  // THE DEFECT
    if (!self->reference_.open(ranged, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) { reference_.reference_fix(ping, out); }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(SingleTurnaround, "single_turnaround")
