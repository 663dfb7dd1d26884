#include "sim/internal/vehicle_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lblcheck::sim {

std::string VehicleLimits::validate() const {
  if (!(max_turn_rate_dps > 0.0) || !std::isfinite(max_turn_rate_dps))
    return "max_turn_rate_dps must be > 0 deg/s";
  if (!(max_speed_mps > 0.0) || !std::isfinite(max_speed_mps))
    return "max_speed_mps must be > 0 m/s";
  if (!(max_accel_mps2 > 0.0) || !std::isfinite(max_accel_mps2))
    return "max_accel_mps2 must be > 0 m/s^2";
  return {};
}

double wrap_deg(double angle_deg) {
  double a = std::fmod(angle_deg, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

double bearing_deg(const Vec3& from, const Vec3& to) {
  const double dx = to.x() - from.x(), dy = to.y() - from.y();
  return std::atan2(dx, dy) * 180.0 / std::numbers::pi;
}

VehicleState step_vehicle(const VehicleState& state, double heading_setpoint_deg,
                          double speed_setpoint_mps, double dt_s, const VehicleLimits& limits) {
  VehicleState next = state;
  const double max_turn_deg = limits.max_turn_rate_dps * dt_s;
  const double turn_deg =
      std::clamp(wrap_deg(heading_setpoint_deg - state.heading_deg), -max_turn_deg, max_turn_deg);
  next.heading_deg = wrap_deg(state.heading_deg + turn_deg);
  const double target_mps = std::clamp(speed_setpoint_mps, 0.0, limits.max_speed_mps);
  const double max_dv = limits.max_accel_mps2 * dt_s;
  next.speed_mps = std::clamp(target_mps, state.speed_mps - max_dv, state.speed_mps + max_dv);
  const double h_rad = next.heading_deg * std::numbers::pi / 180.0;
  next.pos_end_m.x() += next.speed_mps * dt_s * std::sin(h_rad);
  next.pos_end_m.y() += next.speed_mps * dt_s * std::cos(h_rad);
  return next;
}

}  // namespace lblcheck::sim
