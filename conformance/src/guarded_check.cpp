// A property check guarded against a failing create() (properties.h).
#include <string>

#include "core/errors.h"
#include "lblcheck/conformance/properties.h"

namespace lblcheck::conformance {
namespace {

// The paper's own layout (a 100 m square of 4 beacons): every LBL estimator
// must accept it, so refusing it is a failure, not a capability limit.
bool paper_layout(const Genome& g) {
  return static_cast<int>(g[kLayoutKind]) == 0 && static_cast<int>(g[kBeaconCount]) == 4 &&
         g[kBaselineM] == gene_spec(kBaselineM).nominal && g[kLayoutJitter] == 0.0 &&
         g[kBeaconDepthSpreadM] == 0.0;
}

}  // namespace

PropertyResult guarded_check(Property p, EstimatorClient& client, const Genome& g,
                             const PropertyTolerances& tol) {
  const Case c = build_case(g);
  const auto failed_setup = [&](FixKind kind, const std::string& finding, const std::string& why) {
    PropertyResult r;
    r.status = CaseStatus::kFail;
    r.outcome = kind;
    r.finding = finding;
    r.in_create = true;
    r.config = c.config;
    r.ping = exact_ping(c);
    r.truth_end_m = c.truth_end_m;
    r.detail = why;
    return r;
  };
  const int beacons = static_cast<int>(c.config.beacons.size());
  if (beacons > client.capabilities().max_beacons) {
    PropertyResult r;  // beyond what the estimator declared: not sent
    r.status = CaseStatus::kDiscard;
    return r;
  }
  try {
    return check_property(p, client, g, tol);
  } catch (const EstimatorSetupFailure& e) {
    const std::string layout = "layouts of " + std::to_string(beacons) + " beacons";
    switch (e.kind()) {
      case EstimatorSetupFailure::Kind::kCrashed:
        return failed_setup(FixKind::kCrash, "CRASH",
                            "create() crashed on a valid layout (" + layout + "): " + e.what());
      case EstimatorSetupFailure::Kind::kTimedOut:
        return failed_setup(
            FixKind::kTimeout, "TIMEOUT",
            "create() did not answer on a valid layout (" + layout + "): " + e.what());
      case EstimatorSetupFailure::Kind::kRefused:
        break;
    }
    if (paper_layout(g)) {
      return failed_setup(FixKind::kError, "REFUSED_PAPER_LAYOUT",
                          std::string("create() refused the paper's layout (4 beacons on a "
                                      "100 m square), which every LBL estimator must take: ") +
                              e.what());
    }
    PropertyResult r;
    r.status = CaseStatus::kDiscard;
    r.capability_limit = "refuses " + layout;
    r.detail = e.what();
    return r;
  }
}

}  // namespace lblcheck::conformance
