#include "replies/one_way_replies.h"

#include <cmath>

namespace lblcheck {

bool OneWayClocks::perfect() const {
  if (!vehicle.perfect()) return false;
  for (const ClockError& b : beacons)
    if (!b.perfect()) return false;
  return true;
}

std::vector<MovingReply> one_way_replies(const ReplySource& source, const Vec3& ref_t0_end_m,
                                         const VehicleMotion& motion, double t0_s,
                                         const std::vector<double>& delay_s,
                                         const OneWayClocks& clocks, const BackLegSolve& solve) {
  const size_t n = source.beacon_count();
  const Vec3 t0_end_m = transducer_pos_end_m(ref_t0_end_m, motion);
  const StraightLineWater* lines = source.straight_lines();
  std::vector<BeaconReply> at_rest;
  if (!motion.moving()) at_rest = source.replies(t0_end_m);
  std::vector<MovingReply> out(n);
  for (size_t b = 0; b < n; ++b) {
    const double delay = turnaround_at(delay_s, b);
    const ClockError beacon_clock = b < clocks.beacons.size() ? clocks.beacons[b] : ClockError{};
    const double sent_after_s = transmit_after_s(beacon_clock, t0_s, delay);
    MovingReply& r = out[b];
    BeaconReply arrival;
    if (!motion.moving()) {
      arrival = at_rest[b];
    } else {
      // Where the transducer is when the beacon transmits; u later, start + v u.
      const Vec3 start_m = t0_end_m + motion.velocity_end_mps * sent_after_s;
      if (lines != nullptr) {
        arrival.one_way_s = back_leg_s(start_m - lines->beacons_end_m[b], motion.velocity_end_mps,
                                       lines->sound_speed_mps);
        arrival.replied = std::isfinite(arrival.one_way_s);
      } else {
        const BeaconReply first = source.reply(b, start_m);
        if (!first.replied) continue;
        arrival = arrival_while_moving(source, b, start_m, motion.velocity_end_mps, first.one_way_s,
                                       solve, r.iterations);
      }
    }
    if (!arrival.replied) continue;
    r.replied = true;
    r.bounces = arrival.bounces;
    r.legs.out_s = r.legs.back_s =
        measured_one_way_s(clocks.vehicle, t0_s, delay, sent_after_s, arrival.one_way_s);
  }
  return out;
}

}  // namespace lblcheck
