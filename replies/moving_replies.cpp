#include "replies/moving_replies.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lblcheck {
namespace {

MovingReply closed_form(const StraightLineWater& water, size_t b, const Vec3& ref_t0_end_m,
                        const VehicleMotion& motion, double turnaround_s) {
  MovingReply r;
  r.legs = straight_line_legs(water.beacons_end_m[b], ref_t0_end_m, motion, water.sound_speed_mps,
                              turnaround_s);
  r.replied = std::isfinite(r.legs.back_s);
  return r;
}

// Where the triggering arrival jumps, u = T(p(u)) has no root: g(u) - u
// changes sign across the jump without passing zero. Bisection on its sign
// between two iterates that straddle it finds the time of the change.
BeaconReply bracket_jump(const ReplySource& source, size_t b, const Vec3& start_m,
                         const Vec3& velocity_end_mps, double lo_s, double hi_s,
                         const BackLegSolve& solve, int& iterations) {
  auto at = [&](double u_s) {
    ++iterations;
    return source.reply(b, start_m + velocity_end_mps * u_s);
  };
  BeaconReply hi_reply = at(hi_s);
  while (hi_s - lo_s > solve.tolerance_s) {
    const double mid_s = 0.5 * (lo_s + hi_s);
    if (mid_s <= lo_s || mid_s >= hi_s) break;
    const BeaconReply r = at(mid_s);
    if (!r.replied) return r;
    if (r.one_way_s > mid_s) {
      lo_s = mid_s;  // the reply is still on its way at mid
    } else {
      hi_s = mid_s;
      hi_reply = r;
    }
  }
  hi_reply.one_way_s = hi_s;
  return hi_reply;
}

MovingReply iterated(const ReplySource& source, size_t b, const Vec3& ref_t0_end_m,
                     const VehicleMotion& motion, double turnaround_s, const BackLegSolve& solve) {
  MovingReply r;
  const Vec3 t0_end_m = transducer_pos_end_m(ref_t0_end_m, motion);
  const BeaconReply out = source.reply(b, t0_end_m);
  if (!out.replied) return r;
  r.legs.out_s = out.one_way_s;
  r.legs.moved = true;
  // The transducer's place when the beacon replies; u later it is `start + v u`.
  const Vec3 start_m = t0_end_m + motion.velocity_end_mps * (out.one_way_s + turnaround_s);
  const BeaconReply back = arrival_while_moving(source, b, start_m, motion.velocity_end_mps,
                                                out.one_way_s, solve, r.iterations);
  if (!back.replied) return r;
  r.legs.back_s = back.one_way_s;
  r.bounces = std::max(out.bounces, back.bounces);
  r.replied = true;
  return r;
}

}  // namespace

BeaconReply arrival_while_moving(const ReplySource& source, size_t b, const Vec3& start_m,
                                 const Vec3& velocity_end_mps, double first_guess_s,
                                 const BackLegSolve& solve, int& iterations) {
  double u_s = first_guess_s;
  double previous_s = u_s;
  BeaconReply arrival;
  for (int k = 0; k < solve.max_iterations; ++k) {
    ++iterations;
    arrival = source.reply(b, start_m + velocity_end_mps * u_s);
    if (!arrival.replied) return arrival;
    previous_s = u_s;
    u_s = arrival.one_way_s;
    if (std::abs(u_s - previous_s) <= solve.tolerance_s) return arrival;
  }
  return bracket_jump(source, b, start_m, velocity_end_mps, std::min(u_s, previous_s),
                      std::max(u_s, previous_s), solve, iterations);
}

std::string MovingReply::label() const {
  BeaconReply as_one;
  as_one.replied = replied;
  as_one.bounces = bounces;
  return as_one.label();
}

std::vector<MovingReply> moving_replies(const ReplySource& source, const Vec3& ref_t0_end_m,
                                        const VehicleMotion& motion,
                                        const std::vector<double>& turnaround_s,
                                        const BackLegSolve& solve) {
  std::vector<MovingReply> out;
  if (!motion.moving()) {
    // At rest both legs are the one-way time at the transducer.
    for (const BeaconReply& one : source.replies(transducer_pos_end_m(ref_t0_end_m, motion))) {
      MovingReply r;
      r.replied = one.replied;
      r.legs.out_s = r.legs.back_s = one.one_way_s;
      r.bounces = one.bounces;
      out.push_back(r);
    }
    return out;
  }
  const StraightLineWater* lines = source.straight_lines();
  const size_t n = source.beacon_count();
  out.reserve(n);
  for (size_t b = 0; b < n; ++b) {
    const double delay_s = turnaround_at(turnaround_s, b);
    out.push_back(lines ? closed_form(*lines, b, ref_t0_end_m, motion, delay_s)
                        : iterated(source, b, ref_t0_end_m, motion, delay_s, solve));
  }
  return out;
}

std::vector<double> moving_twtt_s(const std::vector<MovingReply>& replies,
                                  const std::vector<double>& turnaround_s) {
  std::vector<double> out;
  out.reserve(replies.size());
  for (size_t b = 0; b < replies.size(); ++b) {
    out.push_back(replies[b].replied ? replies[b].legs.twtt_s(turnaround_at(turnaround_s, b))
                                     : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace lblcheck
