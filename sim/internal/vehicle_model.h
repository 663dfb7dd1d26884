// Kinematic vehicle model for the HIL mission: position, heading, speed and
// depth, driven by heading and speed set-points through turn-rate and speed
// limits (no hydrodynamics: the paper's question is navigation, not control).
#pragma once
#include <string>

#include "core/geometry.h"

namespace lblcheck::sim {

struct VehicleLimits {
  double max_turn_rate_dps = 10.0;  // degrees per second
  double max_speed_mps = 2.5;
  double max_accel_mps2 = 0.5;  // speed changes this fast at most
  // Empty when usable, else why not.
  std::string validate() const;
};

struct VehicleState {
  Vec3 pos_end_m = Vec3::Zero();
  double heading_deg = 0.0;  // compass: 0 = north (+y), 90 = east (+x)
  double speed_mps = 0.0;
};

// Wraps an angle difference to (-180, 180] degrees.
double wrap_deg(double angle_deg);

// Compass bearing (degrees) from `from` to `to` in the horizontal plane.
double bearing_deg(const Vec3& from, const Vec3& to);

// Advances `state` by `dt_s`: heading turns toward `heading_setpoint_deg` by
// at most max_turn_rate * dt, speed moves toward the (clamped) set-point by
// at most max_accel * dt, then the vehicle moves along its new heading.
VehicleState step_vehicle(const VehicleState& state, double heading_setpoint_deg,
                          double speed_setpoint_mps, double dt_s, const VehicleLimits& limits);

}  // namespace lblcheck::sim
