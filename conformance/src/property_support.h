// What the properties share (internal to conformance/): results, fresh fixes, and
// the judgement of one fix against the truth that every property uses, so
// that z, flags, used beacons and ambiguity are judged the same way
// everywhere.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lblcheck/conformance/cases.h"
#include "lblcheck/conformance/fix_measures.h"
#include "lblcheck/conformance/properties.h"
#include "oracle/multilateration.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance::detail {

// Reflection of p across the horizontal line through a and b (z kept): the
// other root of the range circles of a and b.
Vec3 reflect_across(const Vec3& p, const Vec3& a, const Vec3& b);

PropertyResult pass();
PropertyResult discard();

// A failure on `ping`: the estimator's outcome, the finding and what was expected.
PropertyResult fail(const LblConfig& config, const Ping& ping, const Vec3& truth_end_m,
                    const FixOutcome& f, std::string finding, std::string detail);

// configure() then fix(): a fresh estimator for this ping.
FixOutcome fix_fresh(EstimatorClient& client, const LblConfig& config, const Ping& ping);

double fix_tolerance_m(const Case& c, const PropertyTolerances& tol);

// A fix the estimator flagged AMBIGUOUS that is another root: it fits the
// replies about as well as the truth (residual RMS within 3 range sigmas)
// and is a minimum of its own (a step towards the truth does not lower the
// cost, so a sloppy fix beside the truth is not one). Such a root counts even where
// the oracle's own ambiguity threshold, at its noise level, did not call the
// geometry AMBIGUOUS: estimators judge the fit with their own noise.
bool flagged_alternative_root(const LblConfig& config, const Ping& ping, const Vec3& truth_end_m,
                              const FixOutcome& f);

// A fix flagged OUTLIER that is the least-squares answer (the oracle's, to
// within tol_m) to the replies it says it used: the beacons of used_beacons
// when it reports them, else some subset without one or two replies that
// keeps three; or between the answer to all replies and the answer without
// one of them (within a tenth of their distance: what down-weighting that
// reply gives). What an estimator that set replies aside gives; anything
// else flagged OUTLIER is a position the replies do not support.
bool answers_a_reply_subset(const LblConfig& config, const Ping& ping, const FixOutcome& f,
                            double tol_m);

// The answers (the oracle's) to the replies without one of them, for every
// reply, where four or more replied.
std::vector<Vec3> leave_one_out_answers(const LblConfig& config, const Ping& ping);

// "mirror" when fix_end_m is a reflection of truth_end_m across a line of
// two beacons (or the beacons' mean depth), at least 3 tolerances from it; else "off".
std::string shape_of_wrong_fix(const LblConfig& config, const Vec3& truth_end_m,
                               const Vec3& fix_end_m, double tol_m);

// The other root the replies allow: the oracle's mirror when it has one.
// With exact replies the roots are the truth and this.
std::optional<Vec3> mirror_root(const OracleFix& oracle, const Vec3& truth_end_m, double tol_m);

// Judges an OK-or-not fix of exact replies against the truth:
// - a usable fix within tolerance (3-D): pass, unless it raises a false
//   flag (OUTLIER, or AMBIGUOUS where the oracle says the fix is unique);
// - in AMBIGUOUS geometry, the right root is the one nearer the prior when
//   the ping has one, else the truth; the other root is a pass only with the
//   AMBIGUOUS flag (else UNFLAGGED_AMBIGUITY); declining is allowed;
// - elsewhere a wrong fix, a decline or a broken outcome fails where the
//   oracle says WELL_POSED (WRONG_FIX / WRONG_DEPTH / NO_FIX / CRASH ...),
//   and is discarded where the geometry is to blame;
// - `decline_ok`: a decline is a pass (the estimator promised nothing here).
struct AccuracyCheck {
  const char* what = "exact replies";
  bool decline_ok = false;
};
PropertyResult judge_exact_fix(EstimatorClient& client, const Case& c, const LblConfig& config,
                               const Ping& ping, const Vec3& truth_end_m, const FixOutcome& f,
                               const PropertyTolerances& tol, const AccuracyCheck& check);

// The checks of a usable fix that need no truth: used_beacons names only
// beacons that replied, a declared covariance is present. Empty when fine.
std::optional<PropertyResult> check_fix_contract(EstimatorClient& client, const LblConfig& config,
                                                 const Ping& ping, const Vec3& truth_end_m,
                                                 const FixOutcome& f);

}  // namespace lblcheck::conformance::detail
