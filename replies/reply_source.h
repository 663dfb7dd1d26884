// Where a sweep, a mission or a table gets its reply times from: for a
// vehicle position, the one-way reply time of every beacon and which arrival
// produced it. One interface, several physics: `exact` (distance / c),
// `image` (image-method eigen-rays + trigger detection), `grt` (Gaussian ray
// tracing), `table:FILE` (a pre-computed reply-time table with the paper's
// bilinear interpolation) and `arr:FILE` (Bellhop's eigen-rays, synthesised
// and triggered as image and grt are); replies/reply_source_factory.h
// chooses one by name.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lblcheck {

struct Scenario;

// One beacon's reply as the vehicle's transponder would time it.
struct BeaconReply {
  bool replied = false;  // false: nothing reached the trigger level ("none")
  double one_way_s = 0.0;
  int bounces = 0;  // 0 = the direct path triggered; K = an arrival with K reflections did
  // "direct", "bounce:K" or "none" (the table format's vocabulary).
  std::string label() const;
  bool is_direct() const { return replied && bounces == 0; }
};

// Straight lines at one sound speed: what `exact` times.
struct StraightLineWater {
  std::vector<Vec3> beacons_end_m;  // scenario order
  double sound_speed_mps = 0.0;
};

class ReplySource {
 public:
  virtual ~ReplySource() = default;
  // Replies of every beacon (scenario order) for a vehicle at `vehicle_end_m`.
  // Must be safe to call from several threads at once (sweeps share one source).
  // Throws InputError for a position the source cannot model (outside the water).
  virtual std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const = 0;
  virtual size_t beacon_count() const = 0;
  // One beacon's reply (index in scenario order; the caller keeps it in
  // range): what a moving vehicle needs, each leg at its own position.
  // The default asks for every beacon; sources override it to do one.
  virtual BeaconReply reply(size_t beacon, const Vec3& vehicle_end_m) const {
    return replies(vehicle_end_m)[beacon];
  }
  // Set when the source is straight lines in isovelocity water (one_way_s =
  // distance / speed), so a moving vehicle's back leg has a closed form;
  // null for every acoustic model.
  virtual const StraightLineWater* straight_lines() const { return nullptr; }
  // e.g. "exact", "image (trigger 0.005)", for reports.
  virtual std::string describe() const = 0;
};

}  // namespace lblcheck
