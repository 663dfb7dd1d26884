// One beacon's reply from a synthesised signal, shared by the sources that
// synthesise one (image, grt).
#pragma once

#include "acoustics/signal.h"
#include "core/geometry.h"
#include "replies/reply_source.h"

namespace lblcheck {

// At the beacon itself the 1/S amplitude is unbounded: the reply is
// immediate, as a transponder touching the beacon would hear it.
inline bool touches_beacon(const Vec3& vehicle_end_m, const Vec3& beacon_end_m) {
  return (vehicle_end_m - beacon_end_m).norm() < 1e-9;
}

inline BeaconReply immediate_reply() {
  BeaconReply r;
  r.replied = true;
  return r;
}

// The arrival whose envelope first reached the trigger level, or no reply.
inline BeaconReply reply_from_trigger(const TriggerResult& t) {
  BeaconReply r;
  r.replied = t.replied;
  r.one_way_s = t.replied ? t.time_s : 0.0;
  r.bounces = t.replied ? t.bounces : 0;
  return r;
}

}  // namespace lblcheck
