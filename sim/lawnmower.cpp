#include "sim/internal/lawnmower.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.h"
#include "scenarios/mission_lanes.h"
#include "sim/internal/vehicle_model.h"

namespace lblcheck::sim {
namespace {

std::string lane_count_text(double count) {
  char text[32];
  std::snprintf(text, sizeof text, count < 1e9 ? "%.0f" : "%.3g", count);
  return text;
}

}  // namespace

std::vector<Vec3> lawnmower_waypoints(const MissionSpec& spec) {
  if (!(spec.x1_m > spec.x0_m) || !(spec.y1_m > spec.y0_m))
    throw InputError("mission", "area", "needs x1_m > x0_m and y1_m > y0_m");
  if (!(spec.lane_spacing_m > 0.0)) throw InputError("mission", "lane_spacing_m", "must be > 0 m");
  // Compared as a double before any conversion: an absurd count must be
  // refused, not wrapped into a negative int.
  const double lane_count = mission_lane_count(spec);
  if (!(lane_count <= kMaxMissionLanes))
    throw InputError("mission", "lane_spacing_m",
                     "gives " + lane_count_text(lane_count) + " lanes, more than the " +
                         lane_count_text(kMaxMissionLanes) +
                         " a mission may sweep; use a wider lane spacing or a smaller area");
  const int lanes = static_cast<int>(lane_count);
  std::vector<Vec3> out;
  for (int i = 0; i < lanes; ++i) {
    const double x = spec.x0_m + i * spec.lane_spacing_m;
    const bool north = i % 2 == 0;
    out.emplace_back(x, north ? spec.y0_m : spec.y1_m, spec.depth_m);
    out.emplace_back(x, north ? spec.y1_m : spec.y0_m, spec.depth_m);
  }
  return out;
}

double path_length_m(const std::vector<Vec3>& waypoints) {
  double total = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    total += (waypoints[i] - waypoints[i - 1]).head<2>().norm();
  return total;
}

std::optional<double> cross_track_m(const std::vector<Vec3>& waypoints, const Vec3& pos_end_m,
                                    double end_margin_m) {
  const Eigen::Vector2d p = pos_end_m.head<2>();
  double best_m = std::numeric_limits<double>::infinity();
  bool best_mid_leg = false;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Eigen::Vector2d a = waypoints[i - 1].head<2>(), b = waypoints[i].head<2>();
    const double leg_m = (b - a).norm();
    if (leg_m <= 0.0) continue;
    const Eigen::Vector2d u = (b - a) / leg_m;
    const double along_m = std::clamp((p - a).dot(u), 0.0, leg_m);
    const double d_m = (p - (a + u * along_m)).norm();
    if (d_m < best_m) {
      best_m = d_m;
      best_mid_leg = along_m >= end_margin_m && along_m <= leg_m - end_margin_m;
    }
  }
  if (!best_mid_leg) return std::nullopt;
  return best_m;
}

WaypointGuide::WaypointGuide(std::vector<Vec3> waypoints, double lookahead_m)
    : waypoints_(std::move(waypoints)), lookahead_m_(lookahead_m) {}

double WaypointGuide::heading_setpoint_deg(const Vec3& nav_pos_end_m) {
  const Eigen::Vector2d p = nav_pos_end_m.head<2>();
  while (!finished()) {
    const Eigen::Vector2d a = waypoints_[next_ - 1].head<2>(), b = waypoints_[next_].head<2>();
    const double leg_m = (b - a).norm();
    if (leg_m <= 0.0) {
      ++next_;
      continue;
    }
    const Eigen::Vector2d u = (b - a) / leg_m;
    const double along_m = (p - a).dot(u);
    if (along_m >= leg_m) {
      ++next_;
      continue;
    }
    const Eigen::Vector2d target = a + u * (std::max(along_m, 0.0) + lookahead_m_);
    last_heading_deg_ = bearing_deg(nav_pos_end_m, Vec3(target.x(), target.y(), 0.0));
    return last_heading_deg_;
  }
  return last_heading_deg_;
}

}  // namespace lblcheck::sim
