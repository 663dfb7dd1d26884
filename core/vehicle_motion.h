// The vehicle's motion over one ping and the two-way travel time it makes.
// The interrogation leaves at t0 from the transducer at p(t0); the beacon
// hears it one out-leg later, waits its turnaround delay and replies; the
// reply reaches the transducer at p(t_rx), wherever the vehicle has got to by
// then. Over one ping (well under a second) the vehicle's reference point
// moves in a straight line at constant velocity and the heading is constant;
// the transducer sits at a lever arm from the reference point, fixed in the
// body (forward, starboard, down), turned into END (x east, y north, z down)
// by the heading. With isovelocity water the back leg is the root of a
// quadratic (back_leg_s); other channels solve it by iteration (replies/).
#pragma once

#include "core/geometry.h"

namespace lblcheck {

// Fastest vehicle a scenario, sweep or log may state (m/s): far beyond any
// AUV, far below the sound speed the back leg needs it to stay under.
inline constexpr double kMaxVehicleSpeedMps = 100.0;
// Longest transducer lever arm a scenario may give (m): a ship, not an AUV.
inline constexpr double kMaxLeverArmM = 100.0;

struct VehicleMotion {
  // Velocity of the reference point over the ping (END, m/s).
  Vec3 velocity_end_mps = Vec3::Zero();
  // Compass heading (0 = north (+y), 90 = east (+x)): turns the lever arm.
  double heading_deg = 0.0;
  // Transducer offset from the reference point in the body frame: forward,
  // starboard, down (m).
  Vec3 lever_arm_frd_m = Vec3::Zero();

  bool moving() const { return !velocity_end_mps.isZero(0.0); }
  bool has_lever_arm() const { return !lever_arm_frd_m.isZero(0.0); }
  // Nothing to model: the static ping of a vehicle whose transducer is its
  // reference point (the paper's timing, bit for bit).
  bool is_static() const { return !moving() && !has_lever_arm(); }
};

// A vehicle heading where it moves (compass heading of the horizontal
// velocity; north when at rest), the transducer at `lever_arm_frd_m`: what a
// sweep cell or a recorded ping that gives only a velocity means.
VehicleMotion motion_along(const Vec3& velocity_end_mps,
                           const Vec3& lever_arm_frd_m = Vec3::Zero());

// The lever arm in END: forward = (sin h, cos h, 0), starboard = (cos h,
// -sin h, 0), down = (0, 0, 1) for compass heading h.
Vec3 lever_arm_end_m(const VehicleMotion& motion);
// Where the transducer is when the reference point is at ref_end_m.
Vec3 transducer_pos_end_m(const Vec3& ref_end_m, const VehicleMotion& motion);

// The back leg (s): the reply leaves a beacon when the transducer is at
// `from_beacon_m` (transducer minus beacon, END) and the transducer moves at
// `velocity_end_mps`: the root u >= 0 of c u = |from_beacon_m + v u|, i.e.
// (c^2 - |v|^2) u^2 - 2 (w.v) u - |w|^2 = 0, the only non-negative root when
// |v| < c. Computed without cancellation. NaN unless 0 <= |v| < c.
double back_leg_s(const Vec3& from_beacon_m, const Vec3& velocity_end_mps, double sound_speed_mps);

// The two legs of one beacon's round trip; the reply arrives at
// t0 + out_s + turnaround + back_s.
struct RoundTripLegs {
  double out_s = 0.0;   // transducer at p(t0) to the beacon
  double back_s = 0.0;  // the beacon to the transducer at p(t_rx)
  bool moved = false;   // false: back_s is out_s (a vehicle at rest)

  // The round trip (s) with `one_way_noise_s` on each leg: out + turnaround
  // + back. At rest exactly round_trip_s(out + noise, turnaround), the static
  // timing every other path uses, so a vehicle at rest changes no bit.
  double twtt_s(double turnaround_s, double one_way_noise_s = 0.0) const;
};

// Straight lines at one sound speed: the legs for the reference point at
// ref_t0_end_m when the interrogation leaves.
RoundTripLegs straight_line_legs(const Vec3& beacon_end_m, const Vec3& ref_t0_end_m,
                                 const VehicleMotion& motion, double sound_speed_mps,
                                 double turnaround_s);

}  // namespace lblcheck
