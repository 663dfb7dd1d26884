// The verdict of a check: how one case came out (a property on one genome)
// and how a named check of the battery came out. Failures are data, never
// exceptions; a failing case carries what it sent, so it can be replayed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/ping.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance {

enum class CaseStatus { kPass, kFail, kDiscard };  // discard: precondition not met

struct PropertyResult {
  CaseStatus status = CaseStatus::kPass;
  FixKind outcome = FixKind::kOk;  // the estimator's outcome on the failing ping
  // What is wrong, one word (docs/fuzz.md): WRONG_FIX, WRONG_DEPTH, NO_FIX,
  // UNFLAGGED_AMBIGUITY, FALSE_FLAG, SILENT_OUTLIER, COSTLIER_THAN_LS,
  // OVERCONFIDENT, NO_COVARIANCE, BAD_USED_BEACONS, MADE_UP_FIX,
  // NOT_INVARIANT, NOT_RECOVERED, RESET_CHANGED, STATE_DEPENDENT, or the
  // outcome itself (CRASH, TIMEOUT, ERROR, ...).
  std::string finding;
  // For wrong positions: "mirror" (the fix is a reflection of the truth
  // across a beacon line or plane) or "off"; empty otherwise.
  std::string shape;
  uint32_t flags = 0;  // the estimator's flags on the failing fix
  std::string reason;  // the estimator's own reason text on it (shown, never judged)
  std::string detail;  // what was expected and what came back
  // The estimator failed while being created for the case's layout, before
  // the property sent anything: the failure is the layout's, not the property's.
  bool in_create = false;
  // Set on a discard when create() refused a layout the harness holds valid:
  // a capability limit of the estimator, reported apart ("refuses layouts of 5 beacons").
  std::string capability_limit;
  // The failing ping and the configuration it was sent with (the reproducer);
  // for sequences, the pings sent before it, with their true positions.
  LblConfig config;
  Ping ping;
  Vec3 truth_end_m = Vec3::Zero();
  Vec3 fix_end_m = Vec3::Zero();
  std::vector<Ping> earlier_pings;
  std::vector<Vec3> earlier_truths_end_m;
};

// One named check of the battery.
struct CheckResult {
  bool passed = false;
  std::string detail;  // what failed, where (or a summary when passed)
};

}  // namespace lblcheck::conformance
