#include "scenarios/geo_frame.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>

namespace lblcheck {

std::string lat_lon_problem(const LatLon& p, bool origin) {
  if (!std::isfinite(p.lat_deg) || !std::isfinite(p.lon_deg)) {
    return "latitude and longitude must be finite numbers of degrees";
  }
  if (p.lat_deg < -90.0 || p.lat_deg > 90.0) {
    return "latitude must lie between -90 and 90 degrees (north positive)";
  }
  if (p.lon_deg < -180.0 || p.lon_deg > 180.0) {
    return "longitude must lie between -180 and 180 degrees (east positive)";
  }
  if (origin && std::abs(p.lat_deg) == 90.0) {
    return "the origin cannot be a pole: east and north are undefined there";
  }
  return "";
}

GeoFrame::GeoFrame(const LatLon& origin) : origin_(origin) {}

Eigen::Vector2d GeoFrame::to_local_m(const LatLon& p) const {
  const GeographicLib::LocalCartesian frame(origin_.lat_deg, origin_.lon_deg, 0.0);
  double x = 0.0, y = 0.0, up = 0.0;
  frame.Forward(p.lat_deg, p.lon_deg, 0.0, x, y, up);
  return {x, y};
}

LatLon GeoFrame::to_lat_lon(const Eigen::Vector2d& east_north_m) const {
  const GeographicLib::LocalCartesian frame(origin_.lat_deg, origin_.lon_deg, 0.0);
  // The point below (x, y) on the ellipsoid: the tangent plane's "up" at it
  // is found by Newton steps on the height (it converges to below a
  // nanometre in three steps within kMaxGeoDistanceM).
  LatLon p;
  double up_m = 0.0, height_m = 0.0;
  for (int step = 0; step < 6; ++step) {
    frame.Reverse(east_north_m.x(), east_north_m.y(), up_m, p.lat_deg, p.lon_deg, height_m);
    if (std::abs(height_m) < 1e-9) {
      break;
    }
    up_m -= height_m;
  }
  return p;
}

}  // namespace lblcheck
