#include "sweep/verdict.h"
#include "core/nan.h"

#include <cmath>
#include <limits>

namespace lblcheck::sweep {

namespace {
constexpr const char* kVerdictNames[kVerdictCount] = {
    "PASS",    "NO_FIX",  "WRONG_FIX",           "CRASH",
    "TIMEOUT", "INVALID", "UNFLAGGED_AMBIGUITY", "SANDBOX_VIOLATION"};
constexpr const char* kAttributionNames[kAttributionCount] = {"", "ESTIMATOR_DEFECT",
                                                              "GEOMETRY_LIMIT", "SIGNAL"};

double horizontal_m(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}
// A mirror ambiguity that only flips depth (a 3-D solve with every beacon
// in one plane) leaves the horizontal fix unique: for a horizontal verdict
// that geometry is not the limit.
bool horizontally_well_posed(const OracleFix& oracle, double tolerance_m) {
  if (!oracle.usable) return false;
  if (oracle.geometry == GeometryClass::kWellPosed) return true;
  if (oracle.geometry != GeometryClass::kAmbiguous || !oracle.mirror_pos_end_m) return false;
  return horizontal_m(*oracle.mirror_pos_end_m, oracle.pos_end_m) <= tolerance_m;
}

// The wrong one of two roots that fit, when the oracle found two distinct
// ones: the root away from the truth, or with a prior the one farther from
// it (the estimator has nothing else to choose by).
std::optional<Vec3> wrong_root(const OracleFix& oracle, const Vec3& truth_end_m,
                               const std::optional<Vec3>& prior_end_m, double tolerance_m) {
  if (!oracle.usable || oracle.geometry != GeometryClass::kAmbiguous || !oracle.mirror_pos_end_m)
    return std::nullopt;
  const Vec3& a = oracle.pos_end_m;
  const Vec3& b = *oracle.mirror_pos_end_m;
  if ((a - b).norm() <= tolerance_m) return std::nullopt;
  const Vec3& judge_by = prior_end_m ? *prior_end_m : truth_end_m;
  return (a - judge_by).norm() <= (b - judge_by).norm() ? b : a;
}
}  // namespace

const char* to_string(Verdict v) {
  return kVerdictNames[static_cast<int>(v)];
}
const char* to_string(Attribution a) {
  return kAttributionNames[static_cast<int>(a)];
}

std::optional<Verdict> parse_verdict(std::string_view text) {
  for (int i = 0; i < kVerdictCount; ++i) {
    if (text == kVerdictNames[i]) return static_cast<Verdict>(i);
  }
  return std::nullopt;
}

int verdict_severity(Verdict v) {
  switch (v) {
    case Verdict::kSandboxViolation:
      return 6;
    case Verdict::kCrash:
      return 5;
    case Verdict::kTimeout:
      return 4;
    case Verdict::kInvalid:
      return 3;
    case Verdict::kWrongFix:
    case Verdict::kUnflaggedAmbiguity:
      return 2;
    case Verdict::kNoFix:
      return 1;
    case Verdict::kPass:
      return 0;
  }
  return 0;
}

std::optional<Attribution> parse_attribution(std::string_view text) {
  for (int i = 0; i < kAttributionCount; ++i) {
    if (text == kAttributionNames[i]) return static_cast<Attribution>(i);
  }
  return std::nullopt;
}

std::string ToleranceOptions::validate() const {
  if (!std::isfinite(floor_m) || floor_m <= 0.0)
    return "floor_m: the tolerance floor must be > 0 m";
  if (!std::isfinite(k_sigma) || k_sigma < 0.0) return "k_sigma: the tolerance k must be >= 0";
  if (!std::isfinite(noise_sigma_s) || noise_sigma_s < 0.0) return "noise_sigma_s: must be >= 0 s";
  return {};
}

OracleOptions oracle_options_for(const ToleranceOptions& tolerance) {
  OracleOptions o;
  if (tolerance.noise_sigma_s > 0.0) o.timing_sigma_s = tolerance.noise_sigma_s;
  // The sweep uses the oracle's CRB and HDOP, not its covariance: the
  // analytic one is the same for a non-robust solve and cheaper per cell.
  o.covariance = CovarianceSource::kAnalytic;
  return o;
}

Judgement judge(const Vec3& truth_end_m, const FixOutcome& estimate, const OracleFix& oracle,
                const std::vector<double>& twtt_s, const std::vector<bool>& replies_direct,
                const ToleranceOptions& tolerance, const std::optional<Vec3>& prior_end_m,
                bool clocks_disagree) {
  Judgement j;
  // The bound only widens the tolerance when noise is really added: with
  // exact times a correct solver is exact, and the floor is all it needs.
  const double bound_m = tolerance.noise_sigma_s > 0.0 && std::isfinite(oracle.crb_horizontal_m)
                             ? oracle.crb_horizontal_m
                             : 0.0;
  j.tolerance_m = tolerance.floor_m + tolerance.k_sigma * bound_m;
  j.oracle_err_m = oracle.usable ? horizontal_m(oracle.pos_end_m, truth_end_m) : kNaN;
  const bool has_fix = estimate.has_position();
  j.est_err_m = has_fix ? horizontal_m(*estimate.pos_end_m, truth_end_m) : kNaN;
  j.est_dz_m = has_fix ? std::fabs(estimate.pos_end_m->z() - truth_end_m.z()) : kNaN;
  // With a depth reading (a 2-D solve) z is known exactly: judged too.
  const bool depth_given = oracle.solved_dims == 2;

  switch (estimate.kind) {
    case FixKind::kCrash:
      j.verdict = Verdict::kCrash;
      break;
    case FixKind::kTimeout:
      j.verdict = Verdict::kTimeout;
      break;
    case FixKind::kSandboxViolation:
      j.verdict = Verdict::kSandboxViolation;
      break;
    case FixKind::kNoFix:
      j.verdict = Verdict::kNoFix;
      break;
    case FixKind::kInvalidInput:
    case FixKind::kError:
      j.verdict = Verdict::kInvalid;
      break;
    case FixKind::kOk:
      if (!has_fix) {
        j.verdict = Verdict::kInvalid;  // "OK" without a usable position breaks the contract
      } else {
        const bool z_wrong = depth_given && j.est_dz_m > j.tolerance_m;
        j.verdict = j.est_err_m > j.tolerance_m || z_wrong ? Verdict::kWrongFix : Verdict::kPass;
      }
      break;
  }
  // The wrong root, confidently: the estimator's own defect, whatever the
  // reply times (both roots fit them) and the geometry (it could have said so).
  if (estimate.kind == FixKind::kOk && has_fix && (estimate.flags & kFlagAmbiguous) == 0) {
    const std::optional<Vec3> wrong = wrong_root(oracle, truth_end_m, prior_end_m, j.tolerance_m);
    if (wrong && (*estimate.pos_end_m - *wrong).norm() <= j.tolerance_m) {
      j.verdict = Verdict::kUnflaggedAmbiguity;
      j.attribution = Attribution::kEstimatorDefect;
      return j;
    }
  }
  if (j.verdict == Verdict::kPass) return j;
  // Leaving the sandbox is the estimator's doing wherever it happens.
  if (j.verdict == Verdict::kSandboxViolation) {
    j.attribution = Attribution::kEstimatorDefect;
    return j;
  }

  // Attribution, most fundamental cause first.
  bool all_direct = true;
  for (size_t b = 0; b < twtt_s.size(); ++b) {
    const bool direct = b < replies_direct.size() ? replies_direct[b] : Ping::is_reply(twtt_s[b]);
    all_direct = all_direct && direct && Ping::is_reply(twtt_s[b]);
  }
  if (!all_direct) {
    j.attribution = Attribution::kSignal;  // a later arrival triggered, or nothing did
  } else if (!horizontally_well_posed(oracle, j.tolerance_m)) {
    j.attribution = Attribution::kGeometryLimit;  // no solver could do well here
  } else if (j.oracle_err_m <= j.tolerance_m) {
    j.attribution = Attribution::kEstimatorDefect;  // a correct solver fixes this ping
  } else {
    // The oracle is well-posed but off: the reply times themselves are biased
    // (trigger delay inside the ramp). Agreeing with the oracle is then the
    // best possible answer; departing from it is still the estimator's fault.
    const bool agrees = j.verdict == Verdict::kWrongFix &&
                        horizontal_m(*estimate.pos_end_m, oracle.pos_end_m) <= j.tolerance_m;
    // Clocks that disagree make replies that visibly fit no one place (the
    // oracle's residual RMS above 3 range sigmas): declining them or setting
    // some aside (OUTLIER) is what a careful estimator does; the cell still
    // fails, as the replies' fault.
    const bool misfit_shows =
        clocks_disagree && oracle.replies_used > 0 &&
        std::sqrt(oracle.cost_m2 / oracle.replies_used) > 3.0 * oracle.range_sigma_m;
    const bool careful =
        misfit_shows && (estimate.kind == FixKind::kNoFix ||
                         (estimate.kind == FixKind::kOk && (estimate.flags & kFlagOutlier) != 0));
    j.attribution = agrees || careful ? Attribution::kSignal : Attribution::kEstimatorDefect;
  }
  return j;
}

}  // namespace lblcheck::sweep
