// Surveyed positions (latitude and longitude) placed in the local frame.
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

void place(const GeoFrame& frame, const std::optional<LatLon>& surveyed, double& x_m, double& y_m) {
  if (!surveyed || !lat_lon_problem(*surveyed).empty()) {
    return;
  }
  const Eigen::Vector2d local_m = frame.to_local_m(*surveyed);
  x_m = local_m.x();
  y_m = local_m.y();
}

}  // namespace

void place_surveyed_positions(Scenario& s) {
  if (!s.origin || !lat_lon_problem(*s.origin, /*origin=*/true).empty()) {
    return;
  }
  const GeoFrame frame(*s.origin);
  for (size_t i = 0; i < s.beacons.size() && i < s.beacons_lat_lon.size(); ++i) {
    place(frame, s.beacons_lat_lon[i], s.beacons[i].pos_end_m.x(), s.beacons[i].pos_end_m.y());
  }
  if (s.mission) {
    place(frame, s.mission->corner0_lat_lon, s.mission->x0_m, s.mission->y0_m);
    place(frame, s.mission->corner1_lat_lon, s.mission->x1_m, s.mission->y1_m);
  }
}

}  // namespace lblcheck
