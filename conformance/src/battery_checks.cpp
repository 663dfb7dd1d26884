// The checks of the battery (battery.h lists what they share).
#include "conformance/src/battery_checks.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "core/errors.h"
#include "core/nan.h"
#include "lblcheck/conformance/fix_measures.h"
#include "lblcheck/conformance/genome.h"
#include "lblcheck/conformance/properties.h"

namespace lblcheck::conformance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint64_t kRandomSeed = 20240611;

std::string where(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return text;
}

std::string describe(const FixOutcome& fix) {
  std::string out = to_string(fix.kind);
  if (fix.pos_end_m) out += " at " + where(*fix.pos_end_m);
  if (!fix.reason.empty()) out += ": " + fix.reason;
  return out;
}

// Portable uniform draw in [lo, hi): std::uniform_real_distribution differs
// between standard libraries, and the battery must pick the same points everywhere.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Every point must give an OK fix within tolerance of the truth.
CheckResult expect_exact_fixes(EstimatorClient& client, const LblConfig& config,
                               const std::vector<Vec3>& points, double tolerance_m) {
  client.configure(config);
  int failures = 0;
  std::string first;
  double worst_m = 0.0;
  for (const Vec3& truth : points) {
    client.reset();
    const FixOutcome fix = client.fix(exact_ping(config, truth));
    const double error_m = position_error_m(fix, truth);  // NaN without a position
    const bool ok = fix.kind == FixKind::kOk && fix.pos_end_m && error_m <= tolerance_m;
    if (std::isfinite(error_m)) worst_m = std::max(worst_m, error_m);
    if (ok) continue;
    if (failures++ == 0) first = "truth " + where(truth) + " -> " + describe(fix);
  }
  if (failures > 0)
    return fail(std::to_string(failures) + " of " + std::to_string(points.size()) +
                " points failed; first: " + first);
  char text[96];
  std::snprintf(text, sizeof(text), "%zu points, worst error %.3g m", points.size(), worst_m);
  return pass(text);
}

// Every ping must be declined (NO_FIX or INVALID_INPUT), never a position.
CheckResult expect_declined(EstimatorClient& client, const LblConfig& config,
                            const std::vector<std::pair<std::string, Ping>>& pings) {
  client.configure(config);
  for (const auto& [label, ping] : pings) {
    client.reset();
    const FixOutcome fix = client.fix(ping);
    if (fix.pos_end_m || !declined(fix)) return fail(label + " -> " + describe(fix));
  }
  return pass(std::to_string(pings.size()) + " pings declined");
}

LblConfig translated(const LblConfig& config, const Vec3& offset_m) {
  LblConfig out = config;
  for (Beacon& b : out.beacons) b.pos_end_m += offset_m;
  return out;
}

CheckResult exact_at(Subject& s, std::vector<Vec3> points) {
  return expect_exact_fixes(s.client(), standard_config(), points, kExactToleranceM);
}

CheckResult check_random_points(Subject& s) {
  std::mt19937_64 rng(kRandomSeed);
  std::vector<Vec3> points;
  for (int i = 0; i < 64; ++i) {
    const double x = uniform(rng, -50, 150), y = uniform(rng, -50, 150), z = uniform(rng, 2, 18);
    points.emplace_back(x, y, z);
  }
  return exact_at(s, points);
}

CheckResult check_grid(Subject& s) {
  // Odd metres: no point sits exactly on a beacon (zero range).
  std::vector<Vec3> points;
  for (int ix = 0; ix < 50; ++ix)
    for (int iy = 0; iy < 50; ++iy)
      points.emplace_back(1.0 + 2 * ix, 1.0 + 2 * iy, kStandardBeaconDepthM);
  return exact_at(s, points);
}

CheckResult check_one_dropout(Subject& s) {
  const LblConfig config = standard_config();
  s.client().configure(config);
  for (const Vec3& truth : {Vec3(30, 65, 10), Vec3(70, 20, 14)}) {
    for (size_t drop = 0; drop < config.beacons.size(); ++drop) {
      Ping ping = exact_ping(config, truth);
      ping.twtt_s[drop] = kNaN;
      s.client().reset();
      const FixOutcome fix = s.client().fix(ping);
      if (!fix.pos_end_m || (*fix.pos_end_m - truth).norm() > kExactToleranceM)
        return fail(numbered("no reply from beacon ", static_cast<int>(drop) + 1) + ", truth " +
                    where(truth) + " -> " + describe(fix));
    }
  }
  return pass("8 pings with one beacon silent fixed");
}

CheckResult check_too_few_replies(Subject& s) {
  const LblConfig config = standard_config();
  const Ping full = exact_ping(config, Vec3(30, 65, 10));
  std::vector<std::pair<std::string, Ping>> pings;
  for (unsigned mask = 0; mask < 16; ++mask) {
    if (__builtin_popcount(mask) >= 3) continue;
    Ping ping = full;
    std::string label = "replies from beacons {";
    for (int i = 0; i < 4; ++i) {
      if (mask & (1u << i))
        label += numbered(" ", i + 1);
      else
        ping.twtt_s[i] = kNaN;
    }
    pings.emplace_back(label + " }", ping);
  }
  return expect_declined(s.client(), config, pings);
}

CheckResult check_bad_times(Subject& s) {
  const LblConfig config = standard_config();
  const Ping good = exact_ping(config, Vec3(30, 65, 10));
  std::vector<std::pair<std::string, Ping>> pings;
  Ping all_nan = good;
  for (double& t : all_nan.twtt_s) t = kNaN;
  pings.emplace_back("all reply times NaN", all_nan);
  const std::pair<const char*, double> bad[] = {
      {"+inf", kInf}, {"-inf", -kInf}, {"-0.01 s", -0.01}, {"0 s", 0.0}};
  for (const auto& [label, value] : bad) {
    Ping ping = good;
    ping.twtt_s[1] = value;
    pings.emplace_back(std::string("beacon 2 reply time ") + label, ping);
  }
  return expect_declined(s.client(), config, pings);
}

CheckResult check_nan_depth(Subject& s) {
  const LblConfig config = standard_config();
  Ping ping = exact_ping(config, Vec3(30, 65, 10));
  ping.depth_m = kNaN;
  return expect_declined(s.client(), config, {{"depth NaN", ping}});
}

CheckResult check_reset_repeats(Subject& s) {
  const LblConfig config = standard_config();
  EstimatorClient& client = s.client();
  client.configure(config);
  const Ping probe = exact_ping(config, Vec3(30, 65, 10));
  const FixOutcome first = client.fix(probe);
  for (const Vec3& other : {Vec3(70, 20, 10), Vec3(10, 90, 12), Vec3(-40, 130, 10)})
    client.fix(exact_ping(config, other));
  client.reset();
  const FixOutcome again = client.fix(probe);
  if (!same_fix(first, again, 1e-9))
    return fail("first " + describe(first) + ", after reset " + describe(again));
  if (!first.pos_end_m) return fail("no fix to compare: " + describe(first));
  return pass("same fix after reset");
}

CheckResult check_permutation(Subject& s) {
  const LblConfig config = standard_config();
  const int order[] = {2, 0, 3, 1};
  LblConfig permuted = config;
  for (int i = 0; i < 4; ++i) permuted.beacons[i] = config.beacons[order[i]];
  for (const Vec3& truth : {Vec3(30, 65, 10), Vec3(80, 40, 15)}) {
    s.client().configure(config);
    const FixOutcome plain = s.client().fix(exact_ping(config, truth));
    s.client().configure(permuted);
    const FixOutcome shuffled = s.client().fix(exact_ping(permuted, truth));
    if (!plain.pos_end_m || !shuffled.pos_end_m ||
        (*plain.pos_end_m - *shuffled.pos_end_m).norm() > 1e-6)
      return fail("truth " + where(truth) + ": " + describe(plain) + " vs permuted " +
                  describe(shuffled));
  }
  return pass("permuted beacons give the same fixes");
}

CheckResult check_translation(Subject& s) {
  // A UTM-like offset: 500 km east, 4000 km north.
  const Vec3 offset_m(500e3, 4000e3, 0.0);
  const LblConfig moved = translated(standard_config(), offset_m);
  std::vector<Vec3> points;
  for (const Vec3& p : {Vec3(30, 65, 10), Vec3(88, 7, 10), Vec3(150, -20, 12)})
    points.push_back(p + offset_m);
  return expect_exact_fixes(s.client(), moved, points, kExactToleranceM);
}

CheckResult check_sound_speed(Subject& s) {
  LblConfig config = standard_config();
  config.sound_speed_mps = 1480.0;
  return expect_exact_fixes(s.client(), config, {Vec3(30, 65, 10), Vec3(85, 12, 6)},
                            kExactToleranceM);
}

CheckResult check_turnaround(Subject& s) {
  LblConfig config = standard_config();
  config.turnaround_s = 0.05;
  return expect_exact_fixes(s.client(), config, {Vec3(30, 65, 10), Vec3(85, 12, 6)},
                            kExactToleranceM);
}

CheckResult check_beacon_turnarounds(Subject& s) {
  // Four transponders, four delays (one of them the configuration's own).
  LblConfig config = standard_config();
  config.turnaround_s = 0.01;
  const double own_s[4] = {0.01, 0.0, 0.025, 0.004};
  for (size_t b = 0; b < config.beacons.size(); ++b) config.beacons[b].turnaround_s = own_s[b];
  return expect_exact_fixes(s.client(), config, {Vec3(30, 65, 10), Vec3(85, 12, 6)},
                            kExactToleranceM);
}

CheckResult check_unknown_option(Subject& s) {
  const std::string key = "lblcheck_conformance_no_such_option";
  EstimatorOptions options = s.options();
  options.options.insert_or_assign(key, std::string("1"));  // not operator=: GCC 12 -Wrestrict
  try {
    std::unique_ptr<EstimatorClient> client = s.open_with(options);
    client->configure(standard_config());
  } catch (const SetupError& e) {
    const std::string message = e.what();
    if (message.find(key) == std::string::npos)
      return fail("rejected, but the message does not name the key: " + message);
    return pass(message);
  }
  return fail("an unknown option was accepted");
}

// The battery and the fuzzer judge with the same properties: a hand-picked
// case is a genome chosen rather than drawn, so what the battery passes the
// fuzzer passes at that case, and a reproducer's genome could be a check.
struct PickedCase {
  Property property;
  const char* where;                          // for the detail
  std::vector<std::pair<int, double>> genes;  // on top of the paper's geometry
};

CheckResult run_picked(Subject& s, const std::vector<PickedCase>& cases) {
  std::string passed;
  for (const PickedCase& c : cases) {
    Genome g = nominal_genome();
    for (const auto& [gene, value] : c.genes) g[static_cast<size_t>(gene)] = value;
    const PropertyResult r = check_property(c.property, s.client(), g, {});
    if (r.status == CaseStatus::kFail)
      return fail(std::string(c.where) + ": " + (r.finding.empty() ? "" : r.finding + ": ") +
                  r.detail);
    if (!passed.empty()) passed += "; ";
    passed +=
        std::string(c.where) + (r.status == CaseStatus::kDiscard ? " (not owed here)" : " holds");
  }
  return pass(passed);
}

// Vehicle placements of the genome (genome.h): kind 4 the centre, 2 near
// beacon 1 (0.5 + 2.5 u m away, at angle 2 pi v), 3 on the baseline 1-2.
const std::vector<std::pair<int, double>> kAtCentre = {{kVehicleKind, 4}};
const std::vector<std::pair<int, double>> kNearBeacon1 = {
    {kVehicleKind, 2}, {kVehicleU, 0.2}, {kVehicleV, 0.125}};
const std::vector<std::pair<int, double>> kOnBaseline12 = {{kVehicleKind, 3}, {kVehicleU, 0.3}};
const std::vector<std::pair<int, double>> kAt30_65 = {{kVehicleU, 0.3}, {kVehicleV, 0.65}};

std::vector<std::pair<int, double>> with(std::vector<std::pair<int, double>> base,
                                         const std::vector<std::pair<int, double>>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

void add_whole_fix_checks(std::vector<Check>& checks) {
  checks.push_back({"the whole fix: z is the depth reading, no false flag, used beacons replied",
                    [](Subject& s) {
                      return run_picked(s, {{Property::kExact, "centre", kAtCentre},
                                            {Property::kExact, "near beacon 1", kNearBeacon1},
                                            {Property::kExact, "on baseline 1-2", kOnBaseline12}});
                    }});
  checks.push_back(
      {"one reply late by 10 ms: declined, flagged OUTLIER, robust, or least squares",
       [](Subject& s) {
         const auto late = [](double beacons, double late_beacon) {
           return with(
               kAt30_65,
               {{kBeaconCount, beacons}, {kOutlierBeacon, late_beacon}, {kOutlierDelayS, 0.01}});
         };
         return run_picked(s, {{Property::kOutlier, "4 beacons, beacon 2 late", late(4, 1)},
                               {Property::kOutlier, "5 beacons, beacon 3 late", late(5, 2)}});
       }});
  checks.push_back(
      {"replies that meet nowhere: the truth, least squares, or the answer to the replies kept",
       [](Subject& s) {
         return run_picked(
             s, {{Property::kExact, "one-way, the vehicle clock 1 ms ahead, the beacons' off",
                  with(kAt30_65,
                       {{kOneWay, 1}, {kVehicleClockOffsetS, 1e-3}, {kBeaconClockOffsetS, 3e-4}})},
                 {Property::kExact,
                  "moving at 3 m/s 1 m from beacon 1",
                  {{kVehicleKind, 2},
                   {kVehicleU, 0.2},
                   {kVehicleV, 0.2},
                   {kVehicleSpeedMps, 3},
                   {kHeadingRad, 0.5}}}});
       }});
  checks.push_back(
      {"no depth reading: a 3-D fix at the right root, or flagged AMBIGUOUS", [](Subject& s) {
         return run_picked(
             s, {{Property::kNoDepth, "above the beacons", with(kAt30_65, {{kVehicleDepthM, 4}})},
                 {Property::kNoDepth, "below the beacons", with(kAt30_65, {{kVehicleDepthM, 17}})},
                 {Property::kNoDepth, "beacons at several depths",
                  with(kAt30_65, {{kBeaconDepthSpreadM, 12}, {kLayoutSeed, 3}})}});
       }});
  checks.push_back(
      {"a prior (at the mirror root, far off, on a beacon) never spoils the fix", [](Subject& s) {
         return run_picked(
             s, {{Property::kPrior, "prior at the mirror root", with(kAt30_65, {{kPriorKind, 5}})},
                 {Property::kPrior, "prior three layouts off",
                  with(kAt30_65, {{kPriorKind, 3}, {kPriorU, 0.6}})},
                 {Property::kPrior, "prior on beacon 3",
                  with(kAt30_65, {{kPriorKind, 4}, {kPriorU, 0.6}})}});
       }});
  checks.push_back(
      {"noisy replies: error and covariance consistent with the Cramer-Rao bound", [](Subject& s) {
         return run_picked(s,
                           {{Property::kNoise, "centre, 10 us", with(kAtCentre, {{kNoiseSeed, 3}})},
                            {Property::kNoise, "(30, 65), 50 us",
                             with(kAt30_65, {{kNoiseSigmaS, 5e-5}, {kNoiseSeed, 4}})}});
       }});
  checks.push_back(
      {"the same track after three years of uptime gives the same fixes", [](Subject& s) {
         return run_picked(s, {{Property::kTimeInvariance, "t0 = 1e8 s",
                                with(kAt30_65, {{kPingTimeLog10S, 8}})}});
       }});
  checks.push_back(
      {"fixes return 3 pings after a dropout streak; reset() repeats the track", [](Subject& s) {
         const auto streak = [](double kind, double length) {
           return with(kAt30_65, {{kStreakKind, kind},
                                  {kStreakStart, 5},
                                  {kStreakLength, length},
                                  {kHeadingRad, 0.5}});
         };
         return run_picked(s, {{Property::kSequence, "4 pings without replies", streak(0, 4)},
                               {Property::kSequence, "3 pings with two replies", streak(1, 3)},
                               {Property::kSequence, "3 pings with a late reply", streak(2, 3)}});
       }});
}

}  // namespace

std::vector<Check> make_conformance_checks() {
  std::vector<Check> checks;
  checks.push_back({"exact fix at the centre", [](Subject& s) {
                      return exact_at(s, {Vec3(50, 50, 10), Vec3(50, 50, 16)});
                    }});
  for (int b = 0; b < 4; ++b)
    checks.push_back({numbered("exact fix near beacon ", b + 1), [b](Subject& s) {
                        const Vec3 p = near_standard_beacon(b);
                        return exact_at(s, {p, p + Vec3(0, 0, 5)});
                      }});
  for (int b = 0; b < 4; ++b) {
    const int next = (b + 1) % 4;
    checks.push_back(
        {numbered("exact fix on baseline ", b + 1) + numbered("-", next + 1),
         [b, next](Subject& s) { return exact_at(s, on_standard_baseline(b, next)); }});
  }
  checks.push_back({"exact fix outside the square", [](Subject& s) {
                      return exact_at(s, {Vec3(150, 50, 10), Vec3(-60, -40, 10), Vec3(50, 250, 10),
                                          Vec3(230, 180, 10), Vec3(-150, 120, 15)});
                    }});
  checks.push_back({"exact fix at random points", check_random_points});
  checks.push_back({"exact fix on a 2 m grid over the square", check_grid});
  checks.push_back({"exact fix with one beacon silent", check_one_dropout});
  checks.push_back({"fewer than 3 replies give no position", check_too_few_replies});
  checks.push_back({"non-finite, negative or zero reply times give no position", check_bad_times});
  checks.push_back({"NaN depth gives no position", check_nan_depth});
  checks.push_back({"reset then the same ping gives the same answer", check_reset_repeats});
  checks.push_back({"beacon permutation does not change the fix", check_permutation});
  checks.push_back({"translation by 500 km, 4000 km moves the fix with it", check_translation});
  checks.push_back({"the configured sound speed is used", check_sound_speed});
  checks.push_back({"the turnaround delay is honoured", check_turnaround});
  checks.push_back({"each beacon's own turnaround delay is honoured", check_beacon_turnarounds});
  checks.push_back({"unknown option rejected", check_unknown_option});
  add_whole_fix_checks(checks);
  return checks;
}

}  // namespace lblcheck::conformance
