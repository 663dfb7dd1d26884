#include "core/vehicle_motion.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/ping.h"

namespace lblcheck {

VehicleMotion motion_along(const Vec3& velocity_end_mps, const Vec3& lever_arm_frd_m) {
  VehicleMotion m;
  m.velocity_end_mps = velocity_end_mps;
  m.lever_arm_frd_m = lever_arm_frd_m;
  if (velocity_end_mps.head<2>().squaredNorm() > 0.0) {
    m.heading_deg =
        std::atan2(velocity_end_mps.x(), velocity_end_mps.y()) * 180.0 / std::numbers::pi;
  }
  return m;
}

Vec3 lever_arm_end_m(const VehicleMotion& motion) {
  const double h_rad = motion.heading_deg * std::numbers::pi / 180.0;
  const double s = std::sin(h_rad), c = std::cos(h_rad);
  const Vec3 forward(s, c, 0.0), starboard(c, -s, 0.0), down(0.0, 0.0, 1.0);
  const Vec3& arm = motion.lever_arm_frd_m;
  return arm.x() * forward + arm.y() * starboard + arm.z() * down;
}

Vec3 transducer_pos_end_m(const Vec3& ref_end_m, const VehicleMotion& motion) {
  return motion.has_lever_arm() ? Vec3(ref_end_m + lever_arm_end_m(motion)) : ref_end_m;
}

double back_leg_s(const Vec3& from_beacon_m, const Vec3& velocity_end_mps, double sound_speed_mps) {
  const double c2 = sound_speed_mps * sound_speed_mps;
  const double v2 = velocity_end_mps.squaredNorm();
  if (!(sound_speed_mps > 0.0) || !(v2 < c2)) return std::numeric_limits<double>::quiet_NaN();
  const double a = c2 - v2;                              // > 0
  const double b = from_beacon_m.dot(velocity_end_mps);  // half the linear coefficient, negated
  const double w2 = from_beacon_m.squaredNorm();
  const double root = std::sqrt(b * b + a * w2);
  // (b + root) / a loses digits when b < 0 (vehicle closing on the beacon);
  // the product of the roots, -w2 / a, gives the same root as w2 / (root - b).
  if (b >= 0.0) return (b + root) / a;
  return w2 / (root - b);
}

RoundTripLegs straight_line_legs(const Vec3& beacon_end_m, const Vec3& ref_t0_end_m,
                                 const VehicleMotion& motion, double sound_speed_mps,
                                 double turnaround_s) {
  const Vec3 t0_end_m = transducer_pos_end_m(ref_t0_end_m, motion);
  RoundTripLegs legs;
  legs.out_s = (beacon_end_m - t0_end_m).norm() / sound_speed_mps;
  if (!motion.moving()) {
    legs.back_s = legs.out_s;
    return legs;
  }
  // When the beacon replies the transducer has moved on for out + turnaround.
  const Vec3 at_reply_m =
      t0_end_m + motion.velocity_end_mps * (legs.out_s + turnaround_s) - beacon_end_m;
  legs.back_s = back_leg_s(at_reply_m, motion.velocity_end_mps, sound_speed_mps);
  legs.moved = true;
  return legs;
}

double RoundTripLegs::twtt_s(double turnaround_s, double one_way_noise_s) const {
  if (!moved) return round_trip_s(out_s + one_way_noise_s, turnaround_s);
  return (out_s + one_way_noise_s) + turnaround_s + (back_s + one_way_noise_s);
}

}  // namespace lblcheck
