// From the ABI structs to validated ranges: the checks every built-in
// estimator shares, so that bad input is refused the same way everywhere.
// Fixed capacity (LBLCHECK_MAX_BEACONS): a fix never allocates.
#pragma once

#include <array>
#include <string>

#include "core/geometry.h"
#include "lblcheck/estimator_abi.h"

namespace lblcheck::estimators {

// The configuration, checked once at create().
struct BeaconArray {
  int count = 0;
  std::array<Vec3, LBLCHECK_MAX_BEACONS> pos_end_m{};
  // Index of an earlier beacon at the same place (within kCoincidentM), else -1.
  std::array<int, LBLCHECK_MAX_BEACONS> coincides_with{};
  double sound_speed_mps = 0.0;
  std::array<double, LBLCHECK_MAX_BEACONS> turnaround_s{};  // per beacon
};

// Beacons closer than this are the same place: their ranges cannot be told apart.
inline constexpr double kCoincidentM = 1e-3;

// Returns an empty string on success, otherwise why the config is unusable
// (beacon count, non-finite coordinates, sound speed, turnaround).
std::string read_beacons(const lblcheck_config& config, BeaconArray& out);

// One ping's replies as ranges, in beacon order.
struct RangeSet {
  int count = 0;                                   // replies
  std::array<int, LBLCHECK_MAX_BEACONS> beacon{};  // config index of each reply
  std::array<Vec3, LBLCHECK_MAX_BEACONS> beacon_end_m{};
  std::array<double, LBLCHECK_MAX_BEACONS> range_m{};  // one-way slant range
  bool has_depth = false;
  double depth_m = 0.0;
  bool has_prior = false;
  Vec3 prior_end_m = Vec3::Zero();
};

// Converts the ping. Returns LBLCHECK_OK, or LBLCHECK_INVALID_INPUT with the
// reason: beacon count differs from the config, a reply time that is +-inf,
// not after the turnaround (range <= 0) or implies a range over max_range_m,
// a non-finite depth or prior, or two coincident beacons that both replied.
// NaN reply times are "no reply" and simply left out.
lblcheck_status read_ranges(const BeaconArray& beacons, const lblcheck_ping& ping,
                            double max_range_m, RangeSet& out, std::string& reason);

// The same set without reply k (for leave-one-out).
RangeSet without_reply(const RangeSet& set, int k);

}  // namespace lblcheck::estimators
