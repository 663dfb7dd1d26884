// The single-ping properties: each sends one ping (or one ping in two
// forms) to a freshly configured estimator and judges the fix with the
// shared judgement of property_support.h.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <Eigen/SVD>

#include "conformance/src/property_checks.h"
#include "conformance/src/property_support.h"
#include "core/errors.h"
#include "core/nan.h"

namespace lblcheck::conformance::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool oracle_well_posed(const LblConfig& config, const Ping& ping) {
  const OracleFix o = solve_fix(config, ping);
  return o.usable && o.geometry == GeometryClass::kWellPosed;
}

PropertyResult expect_exact(EstimatorClient& client, const Case& c, const LblConfig& config,
                            const Ping& ping, const Vec3& truth, const PropertyTolerances& tol,
                            const char* what) {
  const FixOutcome f = fix_fresh(client, config, ping);
  return judge_exact_fix(client, c, config, ping, truth, f, tol, {what, false});
}

// Replies that are not the ranges of one place: a moving vehicle (the
// estimator is not told the velocity) or one-way times from clocks that
// disagree (it is not told their errors). Two answers are right: the truth
// (an estimator that models what makes them disagree) and the least-squares
// answer to these replies, the oracle's at rest (one that takes them as
// ranges, as the ABI lets it). Judged against the truth alone, every correct
// estimator would fail by the error the motion or the clocks explain.
PropertyResult judge_inexact(EstimatorClient& client, const Case& c, const Ping& ping,
                             const PropertyTolerances& tol, const char* what) {
  const FixOutcome f = fix_fresh(client, c.config, ping);
  const double tol_m = fix_tolerance_m(c, tol);
  const OracleFix at_rest = solve_fix(c.config, ping);
  if (usable_fix(f)) {
    if (auto bad = check_fix_contract(client, c.config, ping, c.truth_end_m, f)) return *bad;
    // Flags are not judged here: replies that fit no one place may fairly
    // be called OUTLIER, and the misfit may make a second root look as good.
    if (position_error_m(f, c.truth_end_m) <= tol_m) return pass();
    if (at_rest.usable && position_error_m(f, at_rest.pos_end_m) <= tol_m) return pass();
    // A fix flagged OUTLIER has set a reply aside; the motion's misfit can
    // look like one (near a beacon a few centimetres of it make the rest
    // disagree by a metre), and the estimator says so: as property 8
    // allows, provided the fix is the answer to the replies it kept.
    if (answers_a_reply_subset(c.config, ping, f, tol_m)) return pass();
  }
  // A decline is fair where the misfit shows: the replies' residual RMS at
  // the static answer above 3 range sigmas (the oracle's, as for a root).
  if (declined(f) && at_rest.usable && at_rest.replies_used > 0 &&
      std::sqrt(at_rest.cost_m2 / at_rest.replies_used) > 3.0 * at_rest.range_sigma_m) {
    return pass();
  }
  const bool apparent = at_rest.usable && at_rest.geometry == GeometryClass::kWellPosed;
  Vec3 expected_end_m = apparent ? at_rest.pos_end_m : c.truth_end_m;
  std::vector<Vec3> answers = leave_one_out_answers(c.config, ping);
  // A fix flagged OUTLIER is judged against the answer to the replies it
  // kept where one matches it across: what is wrong is then its depth.
  if (usable_fix(f) && (f.flags & kFlagOutlier) != 0) {
    for (const Vec3& kept : answers) {
      if (horizontal_error_m(f, kept) <= tol_m) {
        expected_end_m = kept;
        break;
      }
    }
  }
  PropertyResult r =
      judge_exact_fix(client, c, c.config, ping, expected_end_m, f, tol, {what, false});
  // A wrong root is a reflection of one of the right answers, whichever.
  if (r.shape == "off" && usable_fix(f)) {
    answers.push_back(c.truth_end_m);
    if (at_rest.usable) answers.push_back(at_rest.pos_end_m);
    for (const Vec3& right : answers) {
      if (shape_of_wrong_fix(c.config, right, *f.pos_end_m, tol_m) == "mirror") {
        r.shape = "mirror";
        break;
      }
    }
  }
  return r;
}

}  // namespace

PropertyResult check_exact(EstimatorClient& client, const Genome& g,
                           const PropertyTolerances& tol) {
  const Case c = build_case(g);
  if (!c.inexact()) {
    return expect_exact(client, c, c.config, exact_ping(c), c.truth_end_m, tol, "exact replies");
  }
  if (c.config.one_way) {
    return judge_inexact(client, c, one_way_ping(c), tol,
                         "one-way replies timed by clocks that disagree");
  }
  return judge_inexact(client, c, moving_exact_ping(c), tol, "replies of a moving vehicle");
}

PropertyResult check_beacon_order(EstimatorClient& client, const Genome& g,
                                  const PropertyTolerances& tol) {
  const Case c = build_case(g);
  const Ping ping = exact_ping(c);
  const FixOutcome base = fix_fresh(client, c.config, ping);
  const size_t n = c.config.beacons.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Deterministic permutation from the gene; identity is moved by one rotation.
  uint64_t s = static_cast<uint64_t>(g[kPermutationSeed]) + 1;
  for (size_t i = n - 1; i > 0; --i) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(order[i], order[(s >> 33) % (i + 1)]);
  }
  if (std::is_sorted(order.begin(), order.end())) {
    std::rotate(order.begin(), order.begin() + 1, order.end());
  }
  LblConfig permuted = c.config;
  Ping pp = ping;
  for (size_t i = 0; i < n; ++i) {
    permuted.beacons[i] = c.config.beacons[order[i]];
    pp.twtt_s[i] = ping.twtt_s[order[i]];
  }
  const FixOutcome other = fix_fresh(client, permuted, pp);
  if (same_fix(base, other, tol.invariance_m + tol.fix_relative * c.scale_m)) return pass();
  return fail(permuted, pp, c.truth_end_m, other, "NOT_INVARIANT",
              std::string("beacon order changed the fix: original order gave ") +
                  to_string(base.kind) + " at error " +
                  std::to_string(position_error_m(base, c.truth_end_m)) + " m");
}

PropertyResult check_translation(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances& tol) {
  const Case c = build_case(g);
  const Ping ping = exact_ping(c);
  const FixOutcome base = fix_fresh(client, c.config, ping);
  const double th = g[kRotationRad];
  const Vec3 offset(g[kOffsetEastM], g[kOffsetNorthM], 0.0);
  const auto move = [&](const Vec3& p) {
    return Vec3(std::cos(th) * p.x() - std::sin(th) * p.y() + offset.x(),
                std::sin(th) * p.x() + std::cos(th) * p.y() + offset.y(), p.z());
  };
  LblConfig moved = c.config;
  for (Beacon& b : moved.beacons) b.pos_end_m = move(b.pos_end_m);
  const FixOutcome other = fix_fresh(client, moved, ping);  // same reply times
  FixOutcome expected = base;
  if (base.pos_end_m) expected.pos_end_m = move(*base.pos_end_m);
  if (same_fix(expected, other, tol.invariance_m + tol.fix_relative * c.scale_m)) return pass();
  return fail(moved, ping, move(c.truth_end_m), other, "NOT_INVARIANT",
              std::string("translated/rotated scene: the untransformed scene gave ") +
                  to_string(base.kind) + ", the fix did not move with the scene");
}

// At known depth: >= 3 replies fix (WELL_POSED), fewer must not produce a position.
PropertyResult check_reply_count(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances& tol) {
  const Case c = build_case(g);
  Ping ping = exact_ping(c);
  const int n = static_cast<int>(ping.twtt_s.size());
  const int drop = std::min(static_cast<int>(g[kDropouts]), n);
  const int first = static_cast<int>(g[kBadBeacon]) % n;
  for (int k = 0; k < drop; ++k) ping.twtt_s[(first + k) % n] = kNaN;
  const int replies = n - drop;
  if (replies >= 3) {
    return expect_exact(client, c, c.config, ping, c.truth_end_m, tol, "known depth, 3+ replies");
  }
  const FixOutcome f = fix_fresh(client, c.config, ping);
  if (f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput) return pass();
  return fail(c.config, ping, c.truth_end_m, f,
              f.kind == FixKind::kOk ? "MADE_UP_FIX" : to_string(f.kind),
              "known depth, only " + std::to_string(replies) +
                  " replies: expected NO_FIX, never a made-up position");
}

PropertyResult check_bad_input(EstimatorClient& client, const Genome& g,
                               const PropertyTolerances& tol) {
  const Case c = build_case(g);
  LblConfig config = c.config;
  Ping ping = exact_ping(c);
  const int n = static_cast<int>(ping.twtt_s.size());
  const int b = static_cast<int>(g[kBadBeacon]) % n;
  const int kind = static_cast<int>(g[kBadKind]);
  const char* what = "";
  switch (kind) {
    case 0:
      ping.twtt_s[b] = -ping.twtt_s[b] - 0.01;
      what = "a negative reply time";
      break;
    case 1:
      ping.twtt_s[b] = 0.0;
      what = "a zero reply time";
      break;
    case 2:
      ping.twtt_s[b] = kInf;
      what = "an infinite reply time";
      break;
    case 3:
      ping.twtt_s[b] = 1e300;
      what = "a huge reply time";
      break;
    case 4:
      ping.depth_m = kNaN;
      what = "a NaN depth";
      break;
    case 5:
      ping.depth_m = kInf;
      what = "an infinite depth";
      break;
    case 6:
      ping.depth_m = -1e6;
      what = "a depth of -1000 km";
      break;
    case 7:
      std::fill(ping.twtt_s.begin(), ping.twtt_s.end(), kNaN);
      what = "no replies at all";
      break;
    case 8:
      config.beacons[(b + 1) % n].pos_end_m = config.beacons[b].pos_end_m;
      ping.twtt_s = exact_twtt_s(config, c.truth_end_m);
      what = "duplicate beacons";
      break;
    default:
      ping.twtt_s[b] = -kInf;
      what = "a reply time of -inf";
      break;
  }
  FixOutcome f;
  try {
    f = fix_fresh(client, config, ping);
  } catch (const EstimatorSetupFailure& e) {
    // Only a layout that really is bad may be refused; a crash or hang in
    // create() is a defect whatever the layout (the runner records it).
    if (kind == 8 && e.kind() == EstimatorSetupFailure::Kind::kRefused) return pass();
    throw;
  }
  if (f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput) return pass();
  // A correct fix that ignored the bad value is not a failure.
  if (usable_fix(f) && position_error_m(f, c.truth_end_m) <= fix_tolerance_m(c, tol)) {
    return pass();
  }
  return fail(config, ping, c.truth_end_m, f,
              f.kind == FixKind::kOk ? "ACCEPTED_BAD_INPUT" : to_string(f.kind),
              std::string(what) + ": expected NO_FIX or INVALID_INPUT (or a correct fix)");
}

PropertyResult check_determinism(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances&) {
  const Case c = build_case(g);
  const Ping a = exact_ping(c);
  Ping other = a;  // another position in the same layout: state to forget
  Genome g2 = g;
  std::swap(g2[kVehicleU], g2[kVehicleV]);
  other.twtt_s = exact_twtt_s(c.config, build_case(g2).truth_end_m);
  client.configure(c.config);
  const FixOutcome first = client.fix(a);
  client.fix(other);
  // A stateless estimator promises that a fix depends on its ping alone:
  // the same ping after another one, without a reset, is the same fix.
  if (client.capabilities().stateless) {
    const FixOutcome after_other = client.fix(a);
    if (!identical(first, after_other)) {
      return fail(c.config, a, c.truth_end_m, after_other, "STATE_DEPENDENT",
                  std::string("declared stateless, yet the same ping after another gave a "
                              "different answer: first ") +
                      to_string(first.kind));
    }
    client.fix(other);
  }
  client.reset();
  const FixOutcome again = client.fix(a);
  if (identical(first, again)) return pass();
  return fail(
      c.config, a, c.truth_end_m, again, "RESET_CHANGED",
      std::string("same ping after reset gave a different answer: first ") + to_string(first.kind));
}

PropertyResult check_outlier(EstimatorClient& client, const Genome& g,
                             const PropertyTolerances& tol) {
  const Case c = build_case(g);
  const Ping exact = exact_ping(c);
  Ping ping = exact;
  const int n = static_cast<int>(ping.twtt_s.size());
  const int b = static_cast<int>(g[kOutlierBeacon]) % n;
  ping.twtt_s[b] += g[kOutlierDelayS];  // a late multipath trigger
  const double range_error_m = 0.5 * g[kOutlierDelayS] * c.config.sound_speed_mps;
  const FixOutcome f = fix_fresh(client, c.config, ping);
  if (f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput) return pass();  // declined
  if (!usable_fix(f)) {
    return fail(c.config, ping, c.truth_end_m, f, to_string(f.kind), "one late reply");
  }
  if (auto bad = check_fix_contract(client, c.config, ping, c.truth_end_m, f)) return *bad;
  const double tol_m = fix_tolerance_m(c, tol);
  const double err_m = position_error_m(f, c.truth_end_m);
  if (err_m <= tol_m + 0.01 * range_error_m) return pass();  // robust
  if ((f.flags & kFlagOutlier) != 0) {
    // Flagged: the user is told, and the fix is what the replies kept give.
    if (answers_a_reply_subset(c.config, ping, f, tol_m)) return pass();
    return fail(c.config, ping, c.truth_end_m, f, "WRONG_FIX",
                "one reply late by " + std::to_string(range_error_m) +
                    " m of range: the fix, off by " + std::to_string(err_m) +
                    " m, is flagged OUTLIER but is not the least-squares answer to any set of "
                    "the replies it could have kept");
  }
  // Silent and not robust. Where the geometry itself is weak (near-collinear
  // beacons, a vehicle on their line: mirror roots) no solver owes a fix.
  if (!oracle_well_posed(c.config, exact)) return discard();
  const OracleFix o = solve_fix(c.config, ping);
  if (!o.usable) return discard();
  const int replies = reply_count(ping);
  const double ls_cost_m2 = o.cost_m2;  // the global least-squares minimum
  const double evidence_rms_m = std::sqrt(ls_cost_m2 / std::max(replies, 1));
  if (o.dof >= 1 && evidence_rms_m > tol.outlier_evidence_rms_m) {
    return fail(c.config, ping, c.truth_end_m, f, "SILENT_OUTLIER",
                "one reply late by " + std::to_string(range_error_m) +
                    " m of range: the replies are unmistakably inconsistent (residual RMS " +
                    std::to_string(evidence_rms_m) +
                    " m even at the least-squares optimum), yet the fix, off by " +
                    std::to_string(err_m) + " m, is neither flagged OUTLIER nor declined");
  }
  // Not detectable from the replies: the least-squares answer is the best
  // any solver can give, so a fix no costlier than the oracle's is fine.
  // "No costlier" within a tenth of one range variance: along a flat valley
  // a fix that far from the optimum in cost cannot be told from it by the
  // replies, however far it is in metres.
  const double est_cost_m2 = least_squares_cost_m2(c.config, ping, *f.pos_end_m);
  const double range_sigma_m = OracleOptions{}.timing_sigma_s * c.config.sound_speed_mps;
  const double same_cost_m2 = std::max(1e-6 * ls_cost_m2, 0.1 * range_sigma_m * range_sigma_m);
  if (est_cost_m2 <= ls_cost_m2 + same_cost_m2 || (*f.pos_end_m - o.pos_end_m).norm() <= tol_m) {
    return pass();
  }
  return fail(c.config, ping, c.truth_end_m, f, "COSTLIER_THAN_LS",
              "one reply late by " + std::to_string(range_error_m) +
                  " m of range: silent fix off by " + std::to_string(err_m) +
                  " m with least-squares cost " + std::to_string(est_cost_m2) +
                  " m^2, the least-squares optimum costs " + std::to_string(ls_cost_m2) + " m^2");
}

PropertyResult check_prior(EstimatorClient& client, const Genome& g,
                           const PropertyTolerances& tol) {
  const Case c = build_case(g);
  Ping ping = exact_ping(c);
  const double a = 2.0 * std::numbers::pi * g[kPriorU];
  const Vec3 dir(std::cos(a), std::sin(a), 0.0);
  const auto& beacons = c.config.beacons;
  const char* what = "no prior";
  switch (static_cast<int>(g[kPriorKind])) {
    case 0:
      break;
    case 1:
      ping.prior_pos_end_m = c.truth_end_m;
      what = "an exact prior";
      break;
    case 2:
      ping.prior_pos_end_m = c.truth_end_m + 5.0 * dir;
      what = "a prior 5 m off";
      break;
    case 3:
      ping.prior_pos_end_m = c.truth_end_m + 3.0 * c.scale_m * dir;
      what = "a prior three layout sizes off";
      break;
    case 4: {
      const size_t k =
          std::min(beacons.size() - 1, static_cast<size_t>(g[kPriorU] * beacons.size()));
      ping.prior_pos_end_m =
          Vec3(beacons[k].pos_end_m.x(), beacons[k].pos_end_m.y(), c.truth_end_m.z());
      what = "a prior on a beacon";
      break;
    }
    default: {
      // At the other root where there is one, else the reflection across
      // the first baseline (where a two-circle solver's wrong root lies).
      const OracleFix o = solve_fix(c.config, ping);
      const std::optional<Vec3> m = mirror_root(o, c.truth_end_m, fix_tolerance_m(c, tol));
      ping.prior_pos_end_m =
          m ? *m : reflect_across(c.truth_end_m, beacons[0].pos_end_m, beacons[1].pos_end_m);
      what = "a prior at the mirror root";
    }
  }
  return expect_exact(client, c, c.config, ping, c.truth_end_m, tol, what);
}

PropertyResult check_no_depth(EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol) {
  const Case c = build_case(g);
  Vec3 truth = c.truth_end_m;
  // Off the beacons' plane (a vehicle in it has one double root in 3-D):
  // moved 5 m along the plane's normal when closer than 2 m.
  const auto& beacons = c.config.beacons;
  Eigen::MatrixXd centred(3, static_cast<Eigen::Index>(beacons.size()));
  Vec3 mean = Vec3::Zero();
  for (const Beacon& b : beacons) mean += b.pos_end_m / static_cast<double>(beacons.size());
  for (size_t i = 0; i < beacons.size(); ++i)
    centred.col(static_cast<Eigen::Index>(i)) = beacons[i].pos_end_m - mean;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeFullU);
  Vec3 normal = svd.matrixU().col(2);
  if (normal.z() < 0) normal = -normal;
  const double off_plane_m = (truth - mean).dot(normal);
  if (std::fabs(off_plane_m) < 2.0) truth += (5.0 - off_plane_m) * normal;
  if (truth.z() < 0.5) return discard();
  Ping ping;
  ping.t_s = c.t0_s;
  ping.twtt_s = exact_twtt_s(c.config, truth);
  const FixOutcome f = fix_fresh(client, c.config, ping);
  // Declining is fair unless the estimator promised 3-D solves.
  return judge_exact_fix(client, c, c.config, ping, truth, f, tol,
                         {"no depth reading", !client.capabilities().no_depth});
}

}  // namespace lblcheck::conformance::detail
