// The properties over ping sequences: a vehicle on a straight track, pinging
// every few seconds, as an estimator sees it at sea. Filters, dead-reckoning
// blends and time bookkeeping are only exercised here: every other property
// is one ping to a fresh estimator.
#include <algorithm>
#include <cmath>

#include "conformance/src/property_checks.h"
#include "conformance/src/property_support.h"
#include "core/nan.h"

namespace lblcheck::conformance::detail {
namespace {

constexpr double kSpeedMps = 1.5;       // a survey AUV
constexpr double kPingIntervalS = 2.0;  // a typical LBL cycle
// Dead reckoning drifts: the prior a sequence carries walks off the truth by
// this much per ping, so an estimator that returns its prior is caught.
constexpr double kPriorDriftPerPingM = 0.2;
// The time a sequence is moved to when the case's own ping time is 0.
constexpr double kLongUptimeS = 1e8;

struct Track {
  std::vector<Ping> pings;
  std::vector<Vec3> truths_end_m;
};

Track make_track(const Case& c, const Genome& g, int count, double t0_s) {
  Track t;
  const double h = g[kHeadingRad];
  const Vec3 v(kSpeedMps * std::cos(h), kSpeedMps * std::sin(h), 0.0);
  const Vec3 drift_dir(std::cos(h + 1.0), std::sin(h + 1.0), 0.0);
  const bool with_prior = static_cast<int>(g[kPriorKind]) != 0;
  for (int k = 0; k < count; ++k) {
    const Vec3 truth = c.truth_end_m + v * (kPingIntervalS * k);
    Ping p;
    p.t_s = t0_s + kPingIntervalS * k;
    p.twtt_s = exact_twtt_s(c.config, truth);
    p.depth_m = truth.z();
    if (with_prior) p.prior_pos_end_m = truth + drift_dir * (kPriorDriftPerPingM * k);
    t.pings.push_back(std::move(p));
    t.truths_end_m.push_back(truth);
  }
  return t;
}

PropertyResult fail_at(const Case& c, const Track& t, size_t k, const FixOutcome& f,
                       std::string finding, std::string detail) {
  PropertyResult r =
      fail(c.config, t.pings[k], t.truths_end_m[k], f, std::move(finding), std::move(detail));
  r.earlier_pings.assign(t.pings.begin(), t.pings.begin() + static_cast<std::ptrdiff_t>(k));
  r.earlier_truths_end_m.assign(t.truths_end_m.begin(),
                                t.truths_end_m.begin() + static_cast<std::ptrdiff_t>(k));
  return r;
}

bool owed_fix(const LblConfig& config, const Ping& ping) {
  const OracleFix o = solve_fix(config, ping);
  return o.usable && o.geometry == GeometryClass::kWellPosed;
}

std::string describe(const FixOutcome& f, const Vec3& truth) {
  std::string out = to_string(f.kind);
  if (usable_fix(f)) out += " " + std::to_string(position_error_m(f, truth)) + " m off";
  return out;
}

}  // namespace

PropertyResult check_time_invariance(EstimatorClient& client, const Genome& g,
                                     const PropertyTolerances& tol) {
  const Case c = build_case(g);
  const double late_t0_s = c.t0_s > 0.0 ? c.t0_s : kLongUptimeS;
  constexpr int kPings = 6;
  const Track early = make_track(c, g, kPings, 0.0);
  const Track late = make_track(c, g, kPings, late_t0_s);
  client.configure(c.config);
  const std::vector<FixOutcome> a = client.fix_batch(early.pings);
  client.configure(c.config);
  const std::vector<FixOutcome> b = client.fix_batch(late.pings);
  const double tol_m = tol.invariance_m + tol.fix_relative * c.scale_m;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (same_fix(a[k], b[k], tol_m)) continue;
    return fail_at(c, late, k, b[k], "NOT_INVARIANT",
                   "the same " + std::to_string(k + 1) +
                       " pings started at t = " + std::to_string(late_t0_s) +
                       " s instead of t = 0 gave " + describe(b[k], late.truths_end_m[k]) +
                       " instead of " + describe(a[k], early.truths_end_m[k]));
  }
  return pass();
}

PropertyResult check_sequence(EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol) {
  const Case c = build_case(g);
  const int start = static_cast<int>(g[kStreakStart]);
  const int length = static_cast<int>(g[kStreakLength]);
  const int end = start + length;
  const int recovery = tol.recovery_pings;
  const int count = end + recovery + 3;  // three judged pings after the recovery allowance
  Track t = make_track(c, g, count, c.t0_s);
  const int n = static_cast<int>(c.config.beacons.size());
  const int late_beacon = static_cast<int>(g[kOutlierBeacon]) % n;
  const int kind = static_cast<int>(g[kStreakKind]);
  const char* streak = kind == 0   ? "every reply lost"
                       : kind == 1 ? "two replies only"
                                   : "one reply late";
  for (int k = start; k < end; ++k) {
    std::vector<double>& twtt = t.pings[static_cast<size_t>(k)].twtt_s;
    if (kind == 0) {
      std::fill(twtt.begin(), twtt.end(), kNaN);
    } else if (kind == 1) {
      std::fill(twtt.begin() + 2, twtt.end(), kNaN);
    } else {
      twtt[static_cast<size_t>(late_beacon)] += g[kOutlierDelayS];
    }
  }
  client.configure(c.config);
  const std::vector<FixOutcome> first = client.fix_batch(t.pings);
  for (size_t k = 0; k < first.size(); ++k) {
    const FixOutcome& f = first[k];
    if (f.kind == FixKind::kCrash || f.kind == FixKind::kTimeout || f.kind == FixKind::kError ||
        f.kind == FixKind::kSandboxViolation) {
      return fail_at(c, t, k, f, to_string(f.kind),
                     "ping " + std::to_string(k + 1) + " of a track (" + streak + " on pings " +
                         std::to_string(start + 1) + ".." + std::to_string(end) + ")");
    }
  }
  // Fixes are owed from the recovery allowance on, before the streak and
  // again once it has been over for as long.
  const auto judged = [&](int k) { return (k >= recovery && k < start) || k >= end + recovery; };
  bool fixed_before_streak = false;  // recovery means something only after a good start
  for (int k = 0; k < count; ++k) {
    if (!judged(k)) continue;
    const size_t i = static_cast<size_t>(k);
    const FixOutcome& f = first[i];
    if (usable_fix(f) && position_error_m(f, t.truths_end_m[i]) <= tol.sequence_tolerance_m) {
      fixed_before_streak = fixed_before_streak || k < start;
      continue;
    }
    if (!owed_fix(c.config, t.pings[i])) continue;  // the track left good geometry
    if (flagged_alternative_root(c.config, t.pings[i], t.truths_end_m[i], f)) {
      continue;  // another root, and said so
    }
    if (k < start || !fixed_before_streak) {
      return fail_at(c, t, i, f, usable_fix(f) ? "WRONG_FIX" : to_string(f.kind),
                     "ping " + std::to_string(k + 1) +
                         " of a track with exact replies: " + describe(f, t.truths_end_m[i]) +
                         ", expected within " + std::to_string(tol.sequence_tolerance_m) + " m");
    }
    return fail_at(c, t, i, f, "NOT_RECOVERED",
                   std::string("after ") + std::to_string(length) + " pings with " + streak +
                       ", ping " + std::to_string(k + 1) + " (" + std::to_string(k - end + 1) +
                       " pings after the streak ended, " + std::to_string(recovery) +
                       " allowed) gave " + describe(f, t.truths_end_m[i]) +
                       "; fixes must be back within " + std::to_string(tol.sequence_tolerance_m) +
                       " m");
  }
  // reset() is a fresh start: the same sequence again gives the same fixes.
  client.reset();
  const std::vector<FixOutcome> again = client.fix_batch(t.pings);
  for (size_t k = 0; k < first.size() && k < again.size(); ++k) {
    if (identical(first[k], again[k])) continue;
    return fail_at(c, t, k, again[k], "RESET_CHANGED",
                   "after reset() the same track gave, at ping " + std::to_string(k + 1) + ", " +
                       describe(again[k], t.truths_end_m[k]) + " where the first run gave " +
                       describe(first[k], t.truths_end_m[k]));
  }
  return pass();
}

}  // namespace lblcheck::conformance::detail
