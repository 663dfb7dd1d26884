// The shared judgement of one fix (see property_support.h).
#include "conformance/src/property_support.h"
#include "core/nan.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>

namespace lblcheck::conformance::detail {
namespace {

// AMBIGUOUS raised where the oracle finds one well-conditioned answer (DOP
// at most this) on a layout that is nowhere near a line (known depth) or a
// plane (no depth) is a false flag. On a thinner layout the mirror root is a
// real second minimum whose fit an estimator judges with its own noise
// level, which may fairly differ from the oracle's.
constexpr double kFalseAmbiguityMaxDop = 3.0;
constexpr double kClearlyNotThinRatio = 0.4;  // twice the thinness where mirrors appear

// Smallest over largest spread of the beacons that replied (horizontal at
// known depth).
double layout_spread_ratio(const LblConfig& config, const Ping& ping) {
  const bool depth_known = ping.depth_m.has_value();
  std::vector<Vec3> b;
  for (size_t i = 0; i < config.beacons.size() && i < ping.twtt_s.size(); ++i)
    if (Ping::is_reply(ping.twtt_s[i])) b.push_back(config.beacons[i].pos_end_m);
  if (b.empty()) return 0.0;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : b) mean += x / static_cast<double>(b.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& x : b) {
    Vec3 d = x - mean;
    if (depth_known) d.z() = 0.0;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = eig.eigenvalues().cwiseMax(0.0);  // ascending
  const double smallest = depth_known ? l(1) : l(0);
  return l(2) > 0.0 ? std::sqrt(smallest / l(2)) : 0.0;
}

// "mirror" when the fix is a reflection of the truth across a line through
// two beacons (a wrong root of a range intersection) or across the beacons'
// mean depth (the wrong root of a coplanar 3-D solve); "off" otherwise. With
// exact replies a wrong root is exact, so the test is tight, and a reflection
// counts only when it lies away from the truth.
std::string wrong_fix_shape(const LblConfig& config, const Vec3& truth, const Vec3& fix,
                            double tol_m) {
  constexpr double kDistinctRoots = 3.0;  // reflection at least this many tolerances away
  const auto is_mirror = [&](const Vec3& reflection) {
    return (reflection - fix).norm() <= tol_m &&
           (reflection - truth).norm() > kDistinctRoots * tol_m;
  };
  const auto& b = config.beacons;
  for (size_t i = 0; i < b.size(); ++i) {
    for (size_t j = i + 1; j < b.size(); ++j) {
      if (is_mirror(reflect_across(truth, b[i].pos_end_m, b[j].pos_end_m))) return "mirror";
    }
  }
  double mean_z = 0.0;
  for (const Beacon& x : b) mean_z += x.pos_end_m.z() / static_cast<double>(b.size());
  Vec3 flipped = truth;
  flipped.z() = 2.0 * mean_z - truth.z();
  return is_mirror(flipped) ? "mirror" : "off";
}

}  // namespace

std::string shape_of_wrong_fix(const LblConfig& config, const Vec3& truth_end_m,
                               const Vec3& fix_end_m, double tol_m) {
  return wrong_fix_shape(config, truth_end_m, fix_end_m, tol_m);
}

Vec3 reflect_across(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Eigen::Vector2d d = (b - a).head<2>();
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return p;
  const Eigen::Vector2d rel = (p - a).head<2>();
  const Eigen::Vector2d foot = a.head<2>() + d * (rel.dot(d) / len2);
  Vec3 out = p;
  out.head<2>() = 2.0 * foot - p.head<2>();
  return out;
}

PropertyResult pass() {
  return {};
}

PropertyResult discard() {
  PropertyResult r;
  r.status = CaseStatus::kDiscard;
  return r;
}

PropertyResult fail(const LblConfig& config, const Ping& ping, const Vec3& truth_end_m,
                    const FixOutcome& f, std::string finding, std::string detail) {
  PropertyResult r;
  r.status = CaseStatus::kFail;
  r.outcome = f.kind;
  r.finding = std::move(finding);
  r.flags = f.flags;
  r.reason = f.reason;
  r.config = config;
  r.ping = ping;
  r.truth_end_m = truth_end_m;
  r.fix_end_m = position_or_nan(f);
  r.detail = std::move(detail) + " (got " + to_string(f.kind);
  if (f.flags != 0) r.detail += " [" + flags_to_string(f.flags) + "]";
  if (!f.reason.empty()) r.detail += ": " + f.reason;
  r.detail += ")";
  return r;
}

FixOutcome fix_fresh(EstimatorClient& client, const LblConfig& config, const Ping& ping) {
  client.configure(config);
  return client.fix(ping);
}

double fix_tolerance_m(const Case& c, const PropertyTolerances& tol) {
  return tol.fix_floor_m + tol.fix_relative * c.scale_m;
}

bool flagged_alternative_root(const LblConfig& config, const Ping& ping, const Vec3& truth_end_m,
                              const FixOutcome& f) {
  if (!usable_fix(f) || (f.flags & kFlagAmbiguous) == 0) return false;
  // The oracle's default noise (1e-5 s one-way) when the case states none.
  const double sigma_s = config.timing_sigma_s > 0.0 ? config.timing_sigma_s : 1e-5;
  const double range_sigma_m = sigma_s * config.sound_speed_mps;
  const double n = std::max(reply_count(ping), 1);
  const double fix_cost_m2 = least_squares_cost_m2(config, ping, *f.pos_end_m);
  if (!(std::sqrt(fix_cost_m2 / n) <= 3.0 * range_sigma_m)) return false;
  // A root is a minimum: a step of 1 mm towards the truth must not lower the
  // cost (a sloppy fix beside the truth lies on the slope into its basin).
  const Vec3 towards = truth_end_m - *f.pos_end_m;
  if (!(towards.norm() > 0.0)) return false;
  const Vec3 probe = *f.pos_end_m + 1e-3 * towards.normalized();
  return least_squares_cost_m2(config, ping, probe) >= fix_cost_m2 * (1.0 - 1e-9) - 1e-12;
}

namespace {

OracleFix answer_to(const LblConfig& config, const Ping& ping, uint32_t kept) {
  Ping subset = ping;
  for (size_t b = 0; b < subset.twtt_s.size(); ++b)
    if ((kept & (1u << b)) == 0) subset.twtt_s[b] = std::numeric_limits<double>::quiet_NaN();
  return solve_fix(config, subset);
}

bool near(const FixOutcome& f, const OracleFix& o, double tol_m) {
  return o.usable && position_error_m(f, o.pos_end_m) <= tol_m;
}

// Between the answer to all replies and the answer without one (within a
// tenth of their distance): where an estimator that down-weights that reply
// lands.
bool between(const FixOutcome& f, const OracleFix& all, const OracleFix& without, double tol_m) {
  if (!all.usable || !without.usable) return false;
  const Vec3 a = all.pos_end_m, d = without.pos_end_m - a;
  const double t = d.squaredNorm() > 0.0
                       ? std::clamp((*f.pos_end_m - a).dot(d) / d.squaredNorm(), 0.0, 1.0)
                       : 0.0;
  return (*f.pos_end_m - (a + t * d)).norm() <= tol_m + 0.1 * d.norm();
}

}  // namespace

std::vector<Vec3> leave_one_out_answers(const LblConfig& config, const Ping& ping) {
  uint32_t replied = 0;
  for (size_t b = 0; b < ping.twtt_s.size() && b < 32; ++b)
    if (Ping::is_reply(ping.twtt_s[b])) replied |= 1u << b;
  std::vector<Vec3> out;
  if (std::popcount(replied) < 4) return out;
  for (size_t b = 0; b < ping.twtt_s.size() && b < 32; ++b) {
    if ((replied & (1u << b)) == 0) continue;
    const OracleFix o = answer_to(config, ping, replied & ~(1u << b));
    if (o.usable) out.push_back(o.pos_end_m);
  }
  return out;
}

bool answers_a_reply_subset(const LblConfig& config, const Ping& ping, const FixOutcome& f,
                            double tol_m) {
  if (!usable_fix(f) || (f.flags & kFlagOutlier) == 0) return false;
  uint32_t replied = 0;
  for (size_t b = 0; b < ping.twtt_s.size() && b < 32; ++b)
    if (Ping::is_reply(ping.twtt_s[b])) replied |= 1u << b;
  if (f.used_beacons != 0) return near(f, answer_to(config, ping, f.used_beacons & replied), tol_m);
  const int n = std::popcount(replied);
  const OracleFix all = answer_to(config, ping, replied);
  for (size_t i = 0; i < ping.twtt_s.size(); ++i) {
    if ((replied & (1u << i)) == 0 || n - 1 < 3) continue;
    const OracleFix without = answer_to(config, ping, replied & ~(1u << i));
    if (near(f, without, tol_m) || between(f, all, without, tol_m)) return true;
    for (size_t j = i + 1; j < ping.twtt_s.size(); ++j) {
      if ((replied & (1u << j)) == 0 || n - 2 < 3) continue;
      if (near(f, answer_to(config, ping, replied & ~(1u << i) & ~(1u << j)), tol_m)) return true;
    }
  }
  return false;
}

std::optional<Vec3> mirror_root(const OracleFix& oracle, const Vec3& truth_end_m, double tol_m) {
  if (!oracle.usable || oracle.geometry != GeometryClass::kAmbiguous || !oracle.mirror_pos_end_m)
    return std::nullopt;
  const Vec3& a = oracle.pos_end_m;
  const Vec3& b = *oracle.mirror_pos_end_m;
  if ((a - b).norm() <= tol_m) return std::nullopt;  // the roots coincide: nothing to pick
  return (a - truth_end_m).norm() <= (b - truth_end_m).norm() ? b : a;
}

std::optional<PropertyResult> check_fix_contract(EstimatorClient& client, const LblConfig& config,
                                                 const Ping& ping, const Vec3& truth_end_m,
                                                 const FixOutcome& f) {
  if (f.used_beacons != 0) {
    for (size_t b = 0; b < 32; ++b) {
      if ((f.used_beacons >> b & 1u) == 0) continue;
      if (b >= ping.twtt_s.size() || !Ping::is_reply(ping.twtt_s[b])) {
        return fail(config, ping, truth_end_m, f, "BAD_USED_BEACONS",
                    "used_beacons names beacon " + std::to_string(b + 1) + ", which did not reply");
      }
    }
  }
  if (client.capabilities().covariance && !f.covariance_m2) {
    return fail(config, ping, truth_end_m, f, "NO_COVARIANCE",
                "the estimator declares a covariance with every fix; this OK fix has none");
  }
  return std::nullopt;
}

PropertyResult judge_exact_fix(EstimatorClient& client, const Case& c, const LblConfig& config,
                               const Ping& ping, const Vec3& truth_end_m, const FixOutcome& f,
                               const PropertyTolerances& tol, const AccuracyCheck& check) {
  const double tol_m = fix_tolerance_m(c, tol);
  const std::string what = check.what;
  if (f.kind == FixKind::kCrash || f.kind == FixKind::kTimeout ||
      f.kind == FixKind::kSandboxViolation) {
    return fail(config, ping, truth_end_m, f, to_string(f.kind), what + ": expected a fix");
  }
  if (usable_fix(f)) {
    if (auto bad = check_fix_contract(client, config, ping, truth_end_m, f)) return *bad;
  } else if (declined(f) && check.decline_ok) {
    return pass();
  }
  const double err_m = position_error_m(f, truth_end_m);
  const bool at_truth = usable_fix(f) && err_m <= tol_m;
  // The oracle is asked only where the answer depends on it: a wrong or
  // missing fix, a flag to confirm, or a prior that may pick the other root.
  if (at_truth && f.flags == 0 && !ping.prior_pos_end_m) return pass();
  const OracleFix oracle = solve_fix(config, ping);
  const std::optional<Vec3> mirror = mirror_root(oracle, truth_end_m, tol_m);

  if (mirror && usable_fix(f)) {
    // Two roots fit. With a prior the nearer one is right: the estimator
    // has nothing else to choose by. Without one the truth is.
    Vec3 right = truth_end_m, wrong = *mirror;
    // The prior decides only between roots the replies cannot tell apart:
    // where the mirror misfits them by more than the floor, the truth is right.
    const double mirror_rms_m =
        std::sqrt(least_squares_cost_m2(config, ping, *mirror) / std::max(reply_count(ping), 1));
    const bool prior_decides = ping.prior_pos_end_m && mirror_rms_m <= tol.fix_floor_m;
    if (prior_decides &&
        (*mirror - *ping.prior_pos_end_m).norm() < (truth_end_m - *ping.prior_pos_end_m).norm()) {
      std::swap(right, wrong);
    }
    if ((*f.pos_end_m - right).norm() <= tol_m) return pass();
    if ((*f.pos_end_m - wrong).norm() <= tol_m) {
      if ((f.flags & kFlagAmbiguous) != 0) return pass();
      PropertyResult r =
          fail(config, ping, truth_end_m, f, "UNFLAGGED_AMBIGUITY",
               what + ": two positions fit these replies and this fix is the " +
                   (prior_decides ? "one farther from the prior" : "one away from the truth") +
                   ", given without the AMBIGUOUS flag");
      r.shape = "mirror";
      return r;
    }
  }
  if (at_truth) {
    if ((f.flags & kFlagOutlier) != 0) {
      return fail(config, ping, truth_end_m, f, "FALSE_FLAG",
                  what + ": every reply is exact, yet the fix flags an outlier");
    }
    // GDOP, not HDOP: without a depth reading a nearly coplanar layout has a
    // vertical second minimum that HDOP cannot see.
    if ((f.flags & kFlagAmbiguous) != 0 && !mirror && oracle.usable &&
        oracle.geometry == GeometryClass::kWellPosed && oracle.gdop <= kFalseAmbiguityMaxDop &&
        layout_spread_ratio(config, ping) >= kClearlyNotThinRatio) {
      return fail(config, ping, truth_end_m, f, "FALSE_FLAG",
                  what + ": the fix is flagged AMBIGUOUS where only one position fits (GDOP " +
                      std::to_string(oracle.gdop) + ")");
    }
    return pass();
  }
  const bool owed = oracle.usable && oracle.geometry == GeometryClass::kWellPosed;
  if (!owed && !mirror) return discard();  // the geometry, not the estimator
  if (flagged_alternative_root(config, ping, truth_end_m, f)) return pass();
  if (!usable_fix(f)) {
    if (mirror && declined(f)) return pass();  // declining an ambiguous fix is fair
    return fail(config, ping, truth_end_m, f, to_string(f.kind),
                what + ": expected a fix within " + std::to_string(tol_m) + " m");
  }
  const bool horizontal_ok = horizontal_error_m(f, truth_end_m) <= tol_m;
  const bool depth_known = ping.depth_m.has_value();
  PropertyResult r =
      fail(config, ping, truth_end_m, f, horizontal_ok ? "WRONG_DEPTH" : "WRONG_FIX",
           what + ": expected a fix within " + std::to_string(tol_m) + " m, error " +
               std::to_string(err_m) + " m" +
               (horizontal_ok ? (depth_known ? " (z is not the depth reading)" : " (in z)") : ""));
  if (!horizontal_ok) {
    // A wrong root is exact to the solver's precision: the fix tolerance.
    r.shape = wrong_fix_shape(config, truth_end_m, *f.pos_end_m, tol_m);
  }
  return r;
}

}  // namespace lblcheck::conformance::detail
