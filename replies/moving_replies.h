// A moving vehicle's round trips from any reply source: the out leg is the
// source's one-way time at the transducer's place at t0, the back leg its
// one-way time at the place the transducer has reached when the reply
// arrives (reciprocity: a one-way time does not care which way the sound
// goes). That arrival time is the fixed point u = T(p(t0 + out + turnaround
// + u)); for `exact` (straight lines, one sound speed) it is the root of a
// quadratic (core/vehicle_motion.h), for image, grt and table: it is found
// by iteration, a contraction with ratio about |v| / c (1e-3 at 1.5 m/s).
#pragma once

#include <string>
#include <vector>

#include "core/vehicle_motion.h"
#include "replies/reply_source.h"

namespace lblcheck {

struct MovingReply {
  bool replied = false;  // both legs reached the trigger level
  RoundTripLegs legs;
  int bounces = 0;     // the later-arriving reflection count of the two legs (0: both direct)
  int iterations = 0;  // back-leg evaluations (0 for the closed form)
  std::string label() const;  // direct | bounce:K | none, as BeaconReply::label
  bool is_direct() const { return replied && bounces == 0; }
};

struct BackLegSolve {
  int max_iterations = 64;     // fixed-point steps before the bracketing fallback
  double tolerance_s = 1e-13;  // |u_k+1 - u_k| that counts as converged
};

// Beacon b's delay from a list of one per beacon, or of one for all.
inline double turnaround_at(const std::vector<double>& turnaround_s, size_t b) {
  return turnaround_s.size() == 1 ? turnaround_s.front() : turnaround_s.at(b);
}

// A signal leaving beacon b when the transducer is at start_m, the
// transducer moving at velocity_end_mps: its arrival (one_way_s the travel
// time u, the fixed point of u = T(start + v u), bracketed where the
// triggering arrival changes), starting from first_guess_s. Counts the
// source evaluations in `iterations`.
BeaconReply arrival_while_moving(const ReplySource& source, size_t b, const Vec3& start_m,
                                 const Vec3& velocity_end_mps, double first_guess_s,
                                 const BackLegSolve& solve, int& iterations);

// Every beacon's round trip for a reference point at ref_t0_end_m when the
// interrogation leaves. A static motion gives the source's one-way times at
// the transducer unchanged (legs.moved false). Where the triggering arrival
// changes between iterates (a reflection taking over as the vehicle moves),
// the iteration cannot settle; the back leg is then the time at which the
// arrival changes, bracketed to the tolerance, with the later arrival's
// reflection count. Throws what the source throws (a position outside the water).
// `turnaround_s` holds each beacon's turnaround delay, or one for all.
std::vector<MovingReply> moving_replies(const ReplySource& source, const Vec3& ref_t0_end_m,
                                        const VehicleMotion& motion,
                                        const std::vector<double>& turnaround_s,
                                        const BackLegSolve& solve = {});
inline std::vector<MovingReply> moving_replies(const ReplySource& source, const Vec3& ref_t0_end_m,
                                               const VehicleMotion& motion, double turnaround_s,
                                               const BackLegSolve& solve = {}) {
  return moving_replies(source, ref_t0_end_m, motion, std::vector<double>{turnaround_s}, solve);
}

// The round trips (s), NaN where a beacon did not reply; `turnaround_s` as above.
std::vector<double> moving_twtt_s(const std::vector<MovingReply>& replies,
                                  const std::vector<double>& turnaround_s);
inline std::vector<double> moving_twtt_s(const std::vector<MovingReply>& replies,
                                         double turnaround_s) {
  return moving_twtt_s(replies, std::vector<double>{turnaround_s});
}

}  // namespace lblcheck
