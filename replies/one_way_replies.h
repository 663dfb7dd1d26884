// One-way replies with synchronised clocks: each beacon transmits when its
// clock reads the ping time t0 plus its delay (core/clock_model.h), the
// signal reaches the transducer wherever the vehicle has got to, and the
// vehicle's clock times the arrival. For `exact` water the travel time of a
// moving vehicle is the back-leg quadratic (core/vehicle_motion.h), for the
// acoustic models the fixed-point iteration of replies/moving_replies.h.
#pragma once

#include <vector>

#include "core/clock_model.h"
#include "replies/moving_replies.h"

namespace lblcheck {

struct OneWayClocks {
  ClockError vehicle;
  std::vector<ClockError> beacons;  // empty (all perfect) or one per beacon
  bool perfect() const;             // every clock: no offset, no drift
};

// Each beacon's reply as a MovingReply at rest: legs.out_s = legs.back_s =
// the one-way time the vehicle measures, so that legs.twtt_s(delay) is the
// round trip an estimator is given, 2 x measured + delay. `delay_s` holds
// each beacon's delay (its turnaround, here its transmit slot), or one for
// all. Perfect clocks and a vehicle at rest give the source's one-way times
// bit for bit.
std::vector<MovingReply> one_way_replies(const ReplySource& source, const Vec3& ref_t0_end_m,
                                         const VehicleMotion& motion, double t0_s,
                                         const std::vector<double>& delay_s,
                                         const OneWayClocks& clocks,
                                         const BackLegSolve& solve = {});

}  // namespace lblcheck
