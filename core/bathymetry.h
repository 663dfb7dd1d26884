// A sloping bottom: surveyed depths and the plane z = d0 + gx x + gy y that
// the acoustic models reflect off. A flat bottom is Waveguide::depth_m alone;
// a plane through points that all have one depth is exactly that flat bottom
// (zero slope, d0 the depth), so both descriptions give identical results.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lblcheck {

// One surveyed sounding in the local frame (x east, y north, depth down).
struct BathymetryPoint {
  double x_m = 0.0, y_m = 0.0, depth_m = 0.0;
};

// The bottom plane z = depth0_m + slope_x * x + slope_y * y (z down, so a
// positive slope_x deepens toward the east).
struct BottomPlane {
  double depth0_m = 20.0;
  double slope_x = 0.0, slope_y = 0.0;  // dz/dx, dz/dy (m per m)

  double depth_at(double x_m, double y_m) const { return depth0_m + slope_x * x_m + slope_y * y_m; }
  bool is_flat() const { return slope_x == 0.0 && slope_y == 0.0; }
  // Unit normal pointing out of the water (down through the bottom).
  Vec3 outward_normal() const;
  // Signed distance of a point from the plane, > 0 below the bottom.
  double signed_distance_m(const Vec3& p_end_m) const;
  // The point mirrored across the plane.
  Vec3 mirror(const Vec3& p_end_m) const;
  // Angle of the steepest descent from the horizontal, degrees.
  double slope_deg() const;
};

// The steepest bottom a scenario may describe: beyond it the plane is no
// longer a survey's smoothed seabed but a wall, and the bounce count a
// wedge needs grows as pi over its angle.
constexpr double kMaxBottomSlopeDeg = 20.0;

// A surveyed bottom: the points as given and the plane fitted through them.
struct Bathymetry {
  std::vector<BathymetryPoint> points;
  BottomPlane plane;
  // The deepest surveyed point (what Waveguide::depth_m holds with a slope).
  double deepest_m() const;
};

// What is wrong with a list of soundings as a plane's support, naming the
// field (`bathymetry[2].depth_m`, `bathymetry`); nullopt when usable:
// at least 3 finite points, depths > 0, horizontal positions not collinear.
struct BathymetryProblem {
  std::string field, message;
};
std::optional<BathymetryProblem> bathymetry_problem(const std::vector<BathymetryPoint>& points);

// The plane through 3 points, or their least-squares plane (in depth) for
// more; all depths equal give exactly that flat plane. Throws InputError
// (where "bathymetry", the problem's field) for an unusable list.
Bathymetry fit_bathymetry(std::vector<BathymetryPoint> points);

}  // namespace lblcheck
