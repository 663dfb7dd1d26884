// The conformance properties of `lblcheck fuzz` (issue 8). Each property is
// checked on one genome against a configured-per-case estimator; failures
// are data (a PropertyResult), never exceptions. Where a property depends on
// the geometry (a fix is owed only where the oracle says WELL_POSED), the
// Ceres oracle is consulted only when the estimator fails, to confirm the
// failure is the estimator's and not the geometry's: passes stay cheap.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fuzz/fuzz_case.h"
#include "fuzz/genome.h"
#include "transport/estimator_client.h"

namespace lblcheck::fuzz {

enum class Property : int {
  kExact = 1,    // 1 exact replies, WELL_POSED: a fix within tolerance
  kBeaconOrder,  // 2 permuting the beacons does not change the fix
  kTranslation,  // 3 translating (UTM-size) / rotating the scene moves the fix with it
  kReplyCount,   // 4 at known depth: >= 3 replies fix, fewer give NO_FIX
  kNoise,        // 5 noisy replies: error consistent with the oracle's bound
  kBadInput,     // 6 NaN/inf/negative/zero/huge/duplicates: no crash, NO_FIX or INVALID_INPUT
  kDeterminism,  // 7 the same ping after reset gives the same answer
  kOutlier,      // 8 one late reply: flagged or robust, never a silent large error
};
inline constexpr int kPropertyCount = 8;

const char* to_string(Property p);                                // "exact", "beacon-order", ...
std::optional<Property> parse_property(const std::string& name);  // name or number
std::vector<Property> all_properties();

enum class CaseStatus { kPass, kFail, kDiscard };  // discard: precondition not met

struct PropertyResult {
  CaseStatus status = CaseStatus::kPass;
  FixKind outcome = FixKind::kOk;  // the estimator's outcome on the failing ping
  std::string detail;              // what was expected and what came back
  // The failing ping and the configuration it was sent with (the reproducer).
  LblConfig config;
  Ping ping;
  Vec3 truth_end_m = Vec3::Zero();
  Vec3 fix_end_m = Vec3::Zero();
};

// Tolerances shared by the properties (m). Options struct: validate() first.
struct PropertyTolerances {
  double fix_floor_m = 0.01;  // exact replies: |error| <= floor + relative * layout size
  double fix_relative = 1e-7;
  double invariance_m = 0.01;    // properties 2 and 3: fixes agree within this
  double noise_ratio_max = 3.0;  // property 5: mean squared error / CRB^2 at most this
  int noise_pings = 32;          // property 5: pings per case
  double fix_timeout_s = 1.0;    // for messages only
  std::string validate() const;  // empty when valid
};

PropertyResult check_property(Property p, EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol);

// Coarse location of a case for failure signatures: the vehicle's cell in a
// 4 x 4 division of the layout's bounding box ("c2_2" is the centre of a square).
std::string coarse_location(const Genome& g);

}  // namespace lblcheck::fuzz
