// How one ping is judged: the estimator's outcome against the truth, with the
// oracle (solve_fix on the very same ping) saying whether a correct solver
// could have done better. Shared by sweeps and by `lblcheck replay`, so a
// reproducer fails in replay exactly as it failed in the sweep.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.h"
#include "oracle/multilateration.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {

// UNFLAGGED_AMBIGUITY: where two roots fit the replies, a confident fix at
// the wrong one (the one away from the truth, or with a prior the one
// farther from it) without the AMBIGUOUS flag: always the estimator's defect.
enum class Verdict : int {
  kPass = 0,
  kNoFix,
  kWrongFix,
  kCrash,
  kTimeout,
  kInvalid,
  kUnflaggedAmbiguity,
  kSandboxViolation,  // the estimator tried to leave its sandbox
};
inline constexpr int kVerdictCount = 8;
const char* to_string(Verdict v);
std::optional<Verdict> parse_verdict(std::string_view text);
// How bad a verdict is, for ranking: PASS 0, NO_FIX 1, WRONG_FIX and
// UNFLAGGED_AMBIGUITY 2 (a confident wrong answer), INVALID 3, TIMEOUT 4,
// CRASH 5, SANDBOX_VIOLATION 6.
int verdict_severity(Verdict v);

// Why a failing cell fails. kNone for passing cells.
enum class Attribution : int { kNone = 0, kEstimatorDefect, kGeometryLimit, kSignal };
inline constexpr int kAttributionCount = 4;
const char* to_string(Attribution a);  // "" for kNone
std::optional<Attribution> parse_attribution(std::string_view text);

// WRONG_FIX when the horizontal error exceeds floor_m + k * (the oracle's
// Cramer-Rao horizontal bound for the timing noise in use), or, with a depth
// reading, when z is farther than that from it (a depth reading is exact).
struct ToleranceOptions {
  double floor_m = 0.01;
  double k_sigma = 5.0;  // 5: a false alarm per ~1e10 cells for Gaussian noise (chi-square, 2 dof)
  double noise_sigma_s = 0.0;    // one-way timing noise actually added to the pings
  std::string validate() const;  // empty when valid
};

struct Judgement {
  Verdict verdict = Verdict::kPass;
  Attribution attribution = Attribution::kNone;
  double tolerance_m = 0.0;
  double est_err_m = 0.0;     // horizontal; NaN without a fix
  double oracle_err_m = 0.0;  // horizontal; NaN without an oracle fix
  double est_dz_m = 0.0;      // |z - true z| of the estimator's fix; NaN without a fix
};

// `replies_direct[b]`: the reply of beacon b was the direct path (false for a
// later arrival or none); empty = unknown, taken as direct when the ping has
// a reply and as not direct when it has none.
// `prior_end_m`: the ping's prior, which decides the right root where two fit.
// `clocks_disagree`: the replies were timed one way by clocks with errors
// (the scenario's), so they fit no one place by design; where that misfit
// shows, a decline or a fix flagged OUTLIER is then the replies' fault
// (SIGNAL). Only then: elsewhere a decline stays the estimator's (the
// paper's central hole declines where image-method times misfit too).
Judgement judge(const Vec3& truth_end_m, const FixOutcome& estimate, const OracleFix& oracle,
                const std::vector<double>& twtt_s, const std::vector<bool>& replies_direct,
                const ToleranceOptions& tolerance,
                const std::optional<Vec3>& prior_end_m = std::nullopt,
                bool clocks_disagree = false);

// Oracle options that match the noise in use (its covariance and bound are
// for that sigma; with no noise, the oracle default sigma feeds only the HDOP).
OracleOptions oracle_options_for(const ToleranceOptions& tolerance);

}  // namespace lblcheck::sweep
