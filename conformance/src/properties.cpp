// Property names, descriptions and dispatch; the properties themselves are
// in properties_single.cpp, properties_noise.cpp and properties_sequence.cpp.
#include "lblcheck/conformance/properties.h"

#include <algorithm>
#include <cmath>

#include "conformance/src/property_checks.h"

namespace lblcheck::conformance {
namespace {

constexpr const char* kNames[kPropertyCount] = {
    "exact",       "beacon-order", "translation", "reply-count", "noise",           "bad-input",
    "determinism", "outlier",      "prior",       "no-depth",    "time-invariance", "sequence"};

constexpr const char* kDescriptions[kPropertyCount] = {
    "exact replies at known depth: a fix within 1 cm of the truth, z the depth reading, no "
    "false OUTLIER or AMBIGUOUS flag; in ambiguous geometry the other root only when flagged; "
    "when the vehicle moves (up to 3 m/s, not told), within 1 cm of the truth at the "
    "interrogation or of the static least-squares answer",
    "the beacons (and their replies) permuted: the same fix",
    "the scene translated by up to 10,000 km and rotated: the fix moves with it",
    "replies removed: 3 or more still fix, fewer give NO_FIX (never a made-up position)",
    "noisy replies (the noise stated in the configuration): error within 3 x the Cramer-Rao "
    "bound or the least-squares error; a covariance never below the bound, mean NEES within "
    "4 x its expectation",
    "NaN, infinite, negative, zero, huge reply times, bad depths, duplicate beacons: NO_FIX or "
    "INVALID_INPUT (or a correct fix); a crash, hang or error is a defect, a refusal only for "
    "a layout that really is bad",
    "the same ping after reset (and, if declared stateless, after another ping) gives the "
    "identical fix",
    "one reply late: declined, flagged OUTLIER, or within 1 % of the range error; a silent "
    "fix must be the least-squares answer, and only where the replies cannot show the outlier",
    "a dead-reckoning prior (exact, 5 m off, far off, on a beacon, at the mirror root): never "
    "spoils a unique fix; where two roots fit, the one nearer the prior, else flagged",
    "no depth reading, the vehicle off the beacons' plane: a 3-D fix (declining is fair unless "
    "the estimator declares 3-D solves)",
    "the same track started at t = 0 and after up to 30 years of uptime: the same fixes",
    "a track with a streak of lost replies, two replies only, or a late reply: fixes within "
    "10 cm before it and again 3 pings after it; after reset() the identical fixes again",
};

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
    return "fix_floor_m: must be > 0";
  }
  if (!(fix_relative >= 0) || !std::isfinite(fix_relative)) {
    return "fix_relative: must be >= 0";
  }
  if (!(invariance_m > 0) || !std::isfinite(invariance_m)) {
    return "invariance_m: must be > 0";
  }
  if (!(noise_ratio_max > 0) || !std::isfinite(noise_ratio_max)) {
    return "noise_ratio_max: must be > 0";
  }
  if (noise_pings < 2 || noise_pings > 10000) {
    return "noise_pings: must be in 2..10000";
  }
  if (!(covariance_factor >= 1) || !std::isfinite(covariance_factor)) {
    return "covariance_factor: must be >= 1";
  }
  if (!(outlier_evidence_rms_m > 0) || !std::isfinite(outlier_evidence_rms_m)) {
    return "outlier_evidence_rms_m: must be > 0";
  }
  if (recovery_pings < 0 || recovery_pings > 100) {
    return "recovery_pings: must be in 0..100";
  }
  if (!(sequence_tolerance_m > 0) || !std::isfinite(sequence_tolerance_m)) {
    return "sequence_tolerance_m: must be > 0";
  }
  return "";
}

const char* describe(Property p) {
  return kDescriptions[static_cast<int>(p) - 1];
}

PropertyResult check_property(Property p, EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol) {
  using namespace detail;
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
    case Property::kPrior:
      return check_prior(client, g, tol);
    case Property::kNoDepth:
      return check_no_depth(client, g, tol);
    case Property::kTimeInvariance:
      return check_time_invariance(client, g, tol);
    case Property::kSequence:
      return check_sequence(client, g, tol);
  }
  PropertyResult r;
  r.status = CaseStatus::kDiscard;
  return r;
}

std::string coarse_location(const Genome& g) {
  const Case c = build_case(g);
  const Vec3 span = (c.box_hi_m - c.box_lo_m).cwiseMax(Vec3::Constant(1e-9));
  const auto cell = [](double rel) {
    return std::clamp(static_cast<int>(std::floor(rel * 4.0)), -1, 4);
  };
  const int cx = cell((c.truth_end_m.x() - c.box_lo_m.x()) / span.x());
  const int cy =
      span.y() > 1e-6 * span.x() ? cell((c.truth_end_m.y() - c.box_lo_m.y()) / span.y()) : 0;
  return "c" + std::to_string(cx) + "_" + std::to_string(cy);
}

}  // namespace lblcheck::conformance
