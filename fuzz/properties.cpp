// The eight properties. Helpers judge one outcome; each check_* builds its
// pings from the case and returns the first failing ping.
#include "fuzz/properties.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "oracle/multilateration.h"

namespace lblcheck::fuzz {
namespace {

constexpr const char* kNames[kPropertyCount] = {"exact",       "beacon-order", "translation",
                                                "reply-count", "noise",        "bad-input",
                                                "determinism", "outlier"};

double horizontal_error_m(const FixOutcome& f, const Vec3& truth) {
  if (!f.valid) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return (f.pos_end_m - truth).head<2>().norm();
}
bool usable_fix(const FixOutcome& f) {
  return f.kind == FixKind::kOk && f.valid && f.pos_end_m.allFinite();
}
double fix_tolerance_m(const FuzzCase& c, const PropertyTolerances& tol) {
  return tol.fix_floor_m + tol.fix_relative * c.scale_m;
}

PropertyResult fail(const LblConfig& config, const Ping& ping, const Vec3& truth,
                    const FixOutcome& f, std::string detail) {
  PropertyResult r;
  r.status = CaseStatus::kFail;
  r.outcome = f.kind;
  r.config = config;
  r.ping = ping;
  r.truth_end_m = truth;
  r.fix_end_m = f.pos_end_m;
  r.detail = std::move(detail) + " (got " + to_string(f.kind) +
             (f.reason.empty() ? std::string() : ": " + f.reason) + ")";
  return r;
}
PropertyResult pass() {
  return {};
}
PropertyResult discard() {
  PropertyResult r;
  r.status = CaseStatus::kDiscard;
  return r;
}

FixOutcome fix_fresh(EstimatorClient& client, const LblConfig& config, const Ping& ping) {
  client.configure(config);
  return client.fix(ping);
}

bool oracle_well_posed(const LblConfig& config, const Ping& ping) {
  const OracleFix o = solve_fix(config, ping);
  return o.usable && o.geometry == GeometryClass::kWellPosed;
}

// A fix within tolerance of the truth, owed where the oracle says WELL_POSED.
PropertyResult expect_accurate_fix(EstimatorClient& client, const FuzzCase& c,
                                   const LblConfig& config, const Ping& ping, const Vec3& truth,
                                   const PropertyTolerances& tol, const char* what) {
  const FixOutcome f = fix_fresh(client, config, ping);
  const double err = horizontal_error_m(f, truth);
  if (usable_fix(f) && err <= fix_tolerance_m(c, tol)) {
    return pass();
  }
  if (f.kind != FixKind::kCrash && f.kind != FixKind::kTimeout &&
      !oracle_well_posed(config, ping)) {
    return discard();  // the geometry, not the estimator
  }
  return fail(config, ping, truth, f,
              std::string(what) + ": expected a fix within " +
                  std::to_string(fix_tolerance_m(c, tol)) + " m, horizontal error " +
                  std::to_string(err) + " m");
}

PropertyResult check_exact(EstimatorClient& client, const Genome& g,
                           const PropertyTolerances& tol) {
  const FuzzCase c = build_case(g);
  return expect_accurate_fix(client, c, c.config, exact_ping(c), c.truth_end_m, tol,
                             "exact replies");
}

bool same_fix(const FixOutcome& a, const FixOutcome& b, double tol_m) {
  if (a.kind != b.kind || a.valid != b.valid) {
    return false;
  }
  if (!a.valid) {
    return true;
  }
  return (a.pos_end_m - b.pos_end_m).norm() <= tol_m;
}

PropertyResult check_beacon_order(EstimatorClient& client, const Genome& g,
                                  const PropertyTolerances& tol) {
  const FuzzCase c = build_case(g);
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
  if (same_fix(base, other, tol.invariance_m + tol.fix_relative * c.scale_m)) {
    return pass();
  }
  return fail(permuted, pp, c.truth_end_m, other,
              std::string("beacon order changed the fix: original order gave ") +
                  to_string(base.kind) + " at error " +
                  std::to_string(horizontal_error_m(base, c.truth_end_m)) + " m");
}

PropertyResult check_translation(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances& tol) {
  const FuzzCase c = build_case(g);
  const Ping ping = exact_ping(c);
  const FixOutcome base = fix_fresh(client, c.config, ping);
  const double th = g[kRotationRad];
  const Vec3 offset(g[kOffsetEastM], g[kOffsetNorthM], 0.0);
  const auto move = [&](const Vec3& p) {
    return Vec3(std::cos(th) * p.x() - std::sin(th) * p.y() + offset.x(),
                std::sin(th) * p.x() + std::cos(th) * p.y() + offset.y(), p.z());
  };
  LblConfig moved = c.config;
  for (Beacon& b : moved.beacons) {
    b.pos_end_m = move(b.pos_end_m);
  }
  const FixOutcome other = fix_fresh(client, moved, ping);  // same reply times
  FixOutcome expected = base;
  if (base.valid) {
    expected.pos_end_m = move(base.pos_end_m);
  }
  if (same_fix(expected, other, tol.invariance_m + tol.fix_relative * c.scale_m)) {
    return pass();
  }
  return fail(moved, ping, move(c.truth_end_m), other,
              std::string("translated/rotated scene: the untransformed scene gave ") +
                  to_string(base.kind) + ", the fix did not move with the scene");
}

// At known depth: >= 3 replies fix (WELL_POSED), fewer must not produce a position.
PropertyResult check_reply_count(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances& tol) {
  const FuzzCase c = build_case(g);
  Ping ping = exact_ping(c);
  const int n = static_cast<int>(ping.twtt_s.size());
  const int drop = std::min(static_cast<int>(g[kDropouts]), n);
  const int first = static_cast<int>(g[kBadBeacon]) % n;
  for (int k = 0; k < drop; ++k) {
    ping.twtt_s[(first + k) % n] = std::numeric_limits<double>::quiet_NaN();
  }
  const int replies = n - drop;
  if (replies >= 3) {
    return expect_accurate_fix(client, c, c.config, ping, c.truth_end_m, tol,
                               "known depth, 3+ replies");
  }
  const FixOutcome f = fix_fresh(client, c.config, ping);
  if (f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput) {
    return pass();
  }
  return fail(c.config, ping, c.truth_end_m, f,
              "known depth, only " + std::to_string(replies) +
                  " replies: expected NO_FIX, never a made-up position");
}

// How many one-way sigmas of travel time every reply must be clear of its
// turnaround for the noise property: a 6-sigma draw is about 1 in 10^9.
constexpr double kNoiseClearSigmas = 6.0;

PropertyResult check_noise(EstimatorClient& client, const Genome& g,
                           const PropertyTolerances& tol) {
  // The CRB is a linearised bound: valid inside the layout, not metres from a
  // beacon or on a baseline where the range geometry is strongly nonlinear.
  const int where = static_cast<int>(g[kVehicleKind]);
  if (where != 0 && where != 4) {
    return discard();
  }
  const FuzzCase c = build_case(g);
  const Ping exact = exact_ping(c);
  OracleOptions oo;
  oo.timing_sigma_s = g[kNoiseSigmaS];
  // Within a few sigma of a beacon the noise would make replies arrive before
  // they were sent (found by the fuzzer: 14 of 32 noisy pings "declined"
  // were negative reply times), and the CRB does not hold there either.
  for (const double twtt_s : exact.twtt_s) {
    if ((twtt_s - c.config.turnaround_s) / 2.0 < kNoiseClearSigmas * oo.timing_sigma_s) {
      return discard();
    }
  }
  const OracleFix o = solve_fix(c.config, exact, oo);
  if (!o.usable || o.geometry != GeometryClass::kWellPosed) {
    return discard();
  }
  const double crb2 = o.crb_horizontal_m * o.crb_horizontal_m;
  client.configure(c.config);
  NormalStream normal(static_cast<uint64_t>(g[kNoiseSeed]) * 7919 + 1);
  double sum_err2 = 0.0;
  int fixes = 0, declined = 0;
  std::vector<Ping> noisy;
  noisy.reserve(static_cast<size_t>(tol.noise_pings));
  Ping worst_ping = exact;
  FixOutcome worst;
  double worst_err = -1.0;
  for (int i = 0; i < tol.noise_pings; ++i) {
    Ping p = exact;
    // One-way sigma: a round trip carries 2 sigma.
    for (double& t : p.twtt_s) {
      t += 2.0 * oo.timing_sigma_s * normal.next();
    }
    const FixOutcome f = client.fix(p);
    if (f.kind == FixKind::kCrash || f.kind == FixKind::kTimeout || f.kind == FixKind::kError ||
        (f.kind == FixKind::kOk && !usable_fix(f))) {
      return fail(c.config, p, c.truth_end_m, f, "noisy replies: broken outcome");
    }
    if (!usable_fix(f)) {
      ++declined;
      continue;
    }
    const double e = horizontal_error_m(f, c.truth_end_m);
    sum_err2 += e * e;
    ++fixes;
    if (e > worst_err) {
      worst_err = e, worst_ping = p, worst = f;
    }
    noisy.push_back(p);  // fixed: judged against the benchmark on the same replies
  }
  if (declined > tol.noise_pings / 10) {
    return fail(c.config, worst_ping, c.truth_end_m, worst,
                "noisy replies: " + std::to_string(declined) + " of " +
                    std::to_string(tol.noise_pings) + " pings declined in WELL_POSED geometry");
  }
  const double floor2 = tol.fix_floor_m * tol.fix_floor_m;
  const double mse = sum_err2 / std::max(fixes, 1);
  if (mse / (crb2 + floor2) <= tol.noise_ratio_max) {
    return pass();
  }
  // Over the CRB, which is only the linearised limit: where the range
  // geometry is nonlinear at the noise scale (near-degenerate layouts), even
  // the least-squares optimum on the same noisy replies errs beyond it. The
  // bound is then the benchmark's own mean squared error.
  double oracle_err2 = 0.0;
  for (const Ping& p : noisy) {
    const OracleFix on_noise = solve_fix(c.config, p, oo);
    oracle_err2 +=
        on_noise.usable ? (on_noise.pos_end_m - c.truth_end_m).head<2>().squaredNorm() : crb2;
  }
  const double oracle_mse = oracle_err2 / static_cast<double>(noisy.size());
  const double ratio = mse / (std::max(crb2, oracle_mse) + floor2);
  if (ratio <= tol.noise_ratio_max) {
    return pass();
  }
  return fail(c.config, worst_ping, c.truth_end_m, worst,
              "noisy replies: mean squared error " + std::to_string(ratio) +
                  " x the oracle's bound (CRB " + std::to_string(o.crb_horizontal_m) +
                  " m, least-squares RMS " + std::to_string(std::sqrt(oracle_mse)) + " m)");
}

PropertyResult check_bad_input(EstimatorClient& client, const Genome& g,
                               const PropertyTolerances& tol) {
  const FuzzCase c = build_case(g);
  LblConfig config = c.config;
  Ping ping = exact_ping(c);
  const int n = static_cast<int>(ping.twtt_s.size());
  const int b = static_cast<int>(g[kBadBeacon]) % n;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const char* what = "";
  switch (static_cast<int>(g[kBadKind])) {
    case 0:
      ping.twtt_s[b] = -ping.twtt_s[b] - 0.01;
      what = "a negative reply time";
      break;
    case 1:
      ping.twtt_s[b] = 0.0;
      what = "a zero reply time";
      break;
    case 2:
      ping.twtt_s[b] = inf;
      what = "an infinite reply time";
      break;
    case 3:
      ping.twtt_s[b] = 1e300;
      what = "a huge reply time";
      break;
    case 4:
      ping.depth_m = nan;
      what = "a NaN depth";
      break;
    case 5:
      ping.depth_m = inf;
      what = "an infinite depth";
      break;
    case 6:
      ping.depth_m = -1e6;
      what = "a depth of -1000 km";
      break;
    case 7:
      std::fill(ping.twtt_s.begin(), ping.twtt_s.end(), nan);
      what = "no replies at all";
      break;
    case 8:
      config.beacons[(b + 1) % n].pos_end_m = config.beacons[b].pos_end_m;
      ping.twtt_s = exact_twtt_s(config, c.truth_end_m);
      what = "duplicate beacons";
      break;
    default:
      ping.twtt_s[b] = -inf;
      what = "a reply time of -inf";
      break;
  }
  FixOutcome f;
  try {
    f = fix_fresh(client, config, ping);
  } catch (const std::exception&) {
    return pass();  // the configuration was refused at create(): a clear refusal
  }
  if (f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput) {
    return pass();
  }
  // A correct fix that ignored the bad value is not a failure.
  if (usable_fix(f) && horizontal_error_m(f, c.truth_end_m) <= fix_tolerance_m(c, tol)) {
    return pass();
  }
  return fail(config, ping, c.truth_end_m, f,
              std::string(what) + ": expected NO_FIX or INVALID_INPUT (or a correct fix)");
}

bool identical(const FixOutcome& a, const FixOutcome& b) {
  if (a.kind != b.kind || a.valid != b.valid) {
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    const double x = a.pos_end_m[i], y = b.pos_end_m[i];
    // Bit for bit, not by value: determinism means the identical double.
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    if (std::memcmp(&x, &y, sizeof x) != 0 && !(std::isnan(x) && std::isnan(y))) {
      return false;
    }
  }
  return true;
}

PropertyResult check_determinism(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances&) {
  const FuzzCase c = build_case(g);
  const Ping a = exact_ping(c);
  Ping other = a;  // another position in the same layout: state to forget
  Genome g2 = g;
  std::swap(g2[kVehicleU], g2[kVehicleV]);
  other.twtt_s = exact_twtt_s(c.config, build_case(g2).truth_end_m);
  client.configure(c.config);
  const FixOutcome first = client.fix(a);
  client.fix(other);
  client.reset();
  const FixOutcome again = client.fix(a);
  if (identical(first, again)) {
    return pass();
  }
  return fail(
      c.config, a, c.truth_end_m, again,
      std::string("same ping after reset gave a different answer: first ") + to_string(first.kind));
}

PropertyResult check_outlier(EstimatorClient& client, const Genome& g,
                             const PropertyTolerances& tol) {
  const FuzzCase c = build_case(g);
  Ping ping = exact_ping(c);
  const int n = static_cast<int>(ping.twtt_s.size());
  const int b = static_cast<int>(g[kOutlierBeacon]) % n;
  ping.twtt_s[b] += g[kOutlierDelayS];  // a late multipath trigger
  const double range_error_m = 0.5 * g[kOutlierDelayS] * c.config.sound_speed_mps;
  const FixOutcome f = fix_fresh(client, c.config, ping);
  if (f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput) {
    return pass();  // flagged
  }
  if (usable_fix(f)) {
    const double err = horizontal_error_m(f, c.truth_end_m);
    if (err <= fix_tolerance_m(c, tol) + 0.01 * range_error_m) {
      return pass();  // robust
    }
    if (!f.reason.empty() && f.reason != "-") {
      return pass();  // flagged fix
    }
    // Not robust and not flagged: it must at least not amplify the outlier
    // beyond what the benchmark least-squares solver does with the same replies.
    // Where the benchmark itself has no well-posed fix (near-collinear beacons,
    // a vehicle on their line: mirror roots), the geometry is to blame.
    const OracleFix o = solve_fix(c.config, ping);
    if (!o.usable || o.geometry != GeometryClass::kWellPosed) {
      return discard();
    }
    const double ls_err = (o.pos_end_m - c.truth_end_m).head<2>().norm();
    if (err <= 1.5 * ls_err + fix_tolerance_m(c, tol)) {
      return pass();
    }
    return fail(c.config, ping, c.truth_end_m, f,
                "one reply late by " + std::to_string(range_error_m) +
                    " m of range: silent fix off by " + std::to_string(err) +
                    " m, worse than least squares (" + std::to_string(ls_err) + " m)");
  }
  return fail(c.config, ping, c.truth_end_m, f, "one late reply: broken outcome");
}

}  // namespace

const char* to_string(Property p) {
  return kNames[static_cast<int>(p) - 1];
}

std::optional<Property> parse_property(const std::string& name) {
  for (int i = 0; i < kPropertyCount; ++i) {
    if (name == kNames[i] || name == std::to_string(i + 1)) {
      return static_cast<Property>(i + 1);
    }
  }
  return std::nullopt;
}

std::vector<Property> all_properties() {
  std::vector<Property> out;
  for (int i = 1; i <= kPropertyCount; ++i) {
    out.push_back(static_cast<Property>(i));
  }
  return out;
}

std::string PropertyTolerances::validate() const {
  if (!(fix_floor_m > 0) || !std::isfinite(fix_floor_m)) {
    return "fix_floor_m must be > 0";
  }
  if (!(fix_relative >= 0) || !std::isfinite(fix_relative)) {
    return "fix_relative must be >= 0";
  }
  if (!(invariance_m > 0) || !std::isfinite(invariance_m)) {
    return "invariance_m must be > 0";
  }
  if (!(noise_ratio_max > 0) || !std::isfinite(noise_ratio_max)) {
    return "noise_ratio_max must be > 0";
  }
  if (noise_pings < 2 || noise_pings > 10000) {
    return "noise_pings must be in 2..10000";
  }
  return "";
}

PropertyResult check_property(Property p, EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol) {
  switch (p) {
    case Property::kExact:
      return check_exact(client, g, tol);
    case Property::kBeaconOrder:
      return check_beacon_order(client, g, tol);
    case Property::kTranslation:
      return check_translation(client, g, tol);
    case Property::kReplyCount:
      return check_reply_count(client, g, tol);
    case Property::kNoise:
      return check_noise(client, g, tol);
    case Property::kBadInput:
      return check_bad_input(client, g, tol);
    case Property::kDeterminism:
      return check_determinism(client, g, tol);
    case Property::kOutlier:
      return check_outlier(client, g, tol);
  }
  return discard();
}

std::string coarse_location(const Genome& g) {
  const FuzzCase c = build_case(g);
  const Vec3 span = (c.box_hi_m - c.box_lo_m).cwiseMax(Vec3::Constant(1e-9));
  const auto cell = [](double rel) {
    return std::clamp(static_cast<int>(std::floor(rel * 4.0)), -1, 4);
  };
  const int cx = cell((c.truth_end_m.x() - c.box_lo_m.x()) / span.x());
  const int cy =
      span.y() > 1e-6 * span.x() ? cell((c.truth_end_m.y() - c.box_lo_m.y()) / span.y()) : 0;
  return "c" + std::to_string(cx) + "_" + std::to_string(cy);
}

}  // namespace lblcheck::fuzz
