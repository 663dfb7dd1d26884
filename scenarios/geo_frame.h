// WGS-84 latitude and longitude <-> lblcheck's local frame about a surveyed
// origin. The local frame is x east, y north (metres, on the plane tangent
// to the WGS-84 ellipsoid at the origin, GeographicLib's LocalCartesian) and
// z depth below the sea surface (positive down): a left-handed frame, since
// east x north points up. Depth is not converted: it is measured from the
// surface at the point itself, which follows the ellipsoid, not the tangent
// plane (so a beacon 10 km away keeps its depth, though the plane is 8 m
// above the sea there).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace lblcheck {

struct LatLon {
  double lat_deg = 0.0;  // WGS-84 latitude, degrees north
  double lon_deg = 0.0;  // WGS-84 longitude, degrees east
};

// Farthest a point may lie from the origin (m, horizontally). The frame is
// flat: across 100 km its north drifts 0.9 degrees from the local north, and
// an LBL net spans a few kilometres.
inline constexpr double kMaxGeoDistanceM = 100'000.0;

// Why a latitude/longitude cannot be used, or empty: NaN, infinity, a
// latitude outside [-90, 90] or a longitude outside [-180, 180] degrees.
// `origin`: a pole is refused too (east and north are undefined there).
std::string lat_lon_problem(const LatLon& p, bool origin = false);

class GeoFrame {
 public:
  // `origin` must pass lat_lon_problem(origin, true).
  explicit GeoFrame(const LatLon& origin);

  const LatLon& origin() const { return origin_; }
  // x east, y north (m) of a point on the ellipsoid.
  Eigen::Vector2d to_local_m(const LatLon& p) const;
  // The inverse of to_local_m: the point on the ellipsoid below (x, y).
  LatLon to_lat_lon(const Eigen::Vector2d& east_north_m) const;

 private:
  LatLon origin_;
};

}  // namespace lblcheck
