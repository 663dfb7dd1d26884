// The conformance properties: what the fuzzer checks on generated genomes
// and the battery on hand-picked ones. Each property is checked on one genome against a
// configured-per-case estimator; failures are data (a PropertyResult), never exceptions. Where a
// property depends on the geometry (a fix is owed only where the oracle says WELL_POSED), the Ceres
// oracle is consulted only when the estimator fails, to confirm the failure is the estimator's and
// not the geometry's: passes stay cheap.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lblcheck/conformance/cases.h"
#include "lblcheck/conformance/genome.h"
#include "lblcheck/conformance/verdict.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance {

enum class Property : int {
  kExact = 1,       // 1 exact replies, WELL_POSED: a fix within tolerance (z too), no false flag
  kBeaconOrder,     // 2 permuting the beacons does not change the fix
  kTranslation,     // 3 translating (UTM-size) / rotating the scene moves the fix with it
  kReplyCount,      // 4 at known depth: >= 3 replies fix, fewer give NO_FIX
  kNoise,           // 5 noisy replies: error and covariance consistent with the oracle's bound
  kBadInput,        // 6 NaN/inf/negative/zero/huge/duplicates: no crash, NO_FIX or INVALID_INPUT
  kDeterminism,     // 7 the same ping after reset gives the same answer
  kOutlier,         // 8 one late reply: flagged, robust, or the least-squares answer
  kPrior,           // 9 priors (exact, off, far, on a beacon, at the mirror root)
  kNoDepth,         // 10 no depth reading, vehicle off the beacons' plane: a 3-D fix
  kTimeInvariance,  // 11 the same sequence at t = 0 and after years of uptime
  kSequence,        // 12 a track with a dropout or outlier streak: fixes return; reset works
};
inline constexpr int kPropertyCount = 12;

const char* to_string(Property p);                                // "exact", "beacon-order", ...
std::optional<Property> parse_property(const std::string& name);  // name or number
std::vector<Property> all_properties();
// One line: what the property sends and what it judges (for --help and reports).
const char* describe(Property p);

// Tolerances shared by the properties. Options struct: validate() first; its
// messages name the field.
struct PropertyTolerances {
  double fix_floor_m = 0.01;  // exact replies: |error| <= floor + relative * layout size
  double fix_relative = 1e-7;
  double invariance_m = 0.01;    // properties 2, 3, 11: fixes agree within this
  double noise_ratio_max = 3.0;  // property 5: mean squared error / CRB^2 at most this
  int noise_pings = 32;          // property 5: pings per case
  // Property 5, covariance: OVERCONFIDENT when, in some direction, the
  // reported covariance is below the Cramer-Rao bound / this factor, or the
  // mean NEES exceeds this factor times its expectation (the solved dimensions).
  double covariance_factor = 4.0;
  // Property 8: residual RMS (m) at the least-squares optimum above which the
  // replies are unmistakably inconsistent: a silent large error is then a defect.
  double outlier_evidence_rms_m = 2.0;
  // Property 12: pings after a streak within which fixes must be back, and
  // how close (m) a fix of a moving vehicle must then be.
  int recovery_pings = 3;
  double sequence_tolerance_m = 0.1;
  double fix_timeout_s = 1.0;    // for messages only
  std::string validate() const;  // empty when valid
};

PropertyResult check_property(Property p, EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol);

// A property check that records, instead of throwing, an estimator that
// crashed, hung or refused while being configured for a valid layout.
PropertyResult guarded_check(Property p, EstimatorClient& client, const Genome& g,
                             const PropertyTolerances& tol);

// Coarse location of a case, shown in reports (never in a signature): the
// vehicle's cell in a 4 x 4 division of the layout's bounding box ("c2_2" is
// the centre of a square).
std::string coarse_location(const Genome& g);

}  // namespace lblcheck::conformance
