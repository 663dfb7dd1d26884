#include "core/bathymetry.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.h"

namespace lblcheck {
namespace {

std::string point_field(size_t i, const char* member) {
  return "bathymetry[" + std::to_string(i) + "]." + member;
}

// Collinear (or coincident) horizontal positions leave the plane's tilt
// across their line undetermined: the smaller principal spread of the
// positions, relative to the larger, says how close to that they are.
bool collinear(const std::vector<BathymetryPoint>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += Eigen::Vector2d(p.x_m, p.y_m);
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = Eigen::Vector2d(p.x_m, p.y_m) - mean;
    spread += d * d.transpose();
  }
  const Eigen::Vector2d eigen =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(spread).eigenvalues();
  return !(eigen(1) > 0.0) || eigen(0) <= 1e-12 * eigen(1);
}

}  // namespace

Vec3 BottomPlane::outward_normal() const {
  return Vec3(-slope_x, -slope_y, 1.0).normalized();
}

double BottomPlane::signed_distance_m(const Vec3& p) const {
  return (p.z() - depth_at(p.x(), p.y())) / std::sqrt(1.0 + slope_x * slope_x + slope_y * slope_y);
}

Vec3 BottomPlane::mirror(const Vec3& p) const {
  return p - 2.0 * signed_distance_m(p) * outward_normal();
}

double BottomPlane::slope_deg() const {
  return std::atan(std::hypot(slope_x, slope_y)) * 180.0 / std::numbers::pi;
}

double Bathymetry::deepest_m() const {
  double deepest = 0.0;
  for (const auto& p : points) deepest = std::max(deepest, p.depth_m);
  return deepest;
}

std::optional<BathymetryProblem> bathymetry_problem(const std::vector<BathymetryPoint>& points) {
  if (points.size() < 3)
    return BathymetryProblem{"bathymetry",
                             "a sloping bottom needs at least 3 points {x_m, y_m, "
                             "depth_m}, got " +
                                 std::to_string(points.size()) +
                                 "; for a flat bottom give depth_m alone"};
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!std::isfinite(p.x_m)) return BathymetryProblem{point_field(i, "x_m"), "must be finite"};
    if (!std::isfinite(p.y_m)) return BathymetryProblem{point_field(i, "y_m"), "must be finite"};
    if (!std::isfinite(p.depth_m) || p.depth_m <= 0.0)
      return BathymetryProblem{
          point_field(i, "depth_m"),
          "a bottom depth must be finite and > 0 m, got " + std::to_string(p.depth_m)};
  }
  if (collinear(points))
    return BathymetryProblem{"bathymetry",
                             "the points' horizontal positions lie on one line (or coincide): "
                             "they do not determine a plane; add a point off that line"};
  return std::nullopt;
}

Bathymetry fit_bathymetry(std::vector<BathymetryPoint> points) {
  if (const auto problem = bathymetry_problem(points))
    throw InputError("bathymetry", problem->field, problem->message);
  Bathymetry out;
  out.points = std::move(points);
  const auto& pts = out.points;
  const bool level = std::all_of(pts.begin(), pts.end(), [&](const BathymetryPoint& p) {
    return p.depth_m == pts.front().depth_m;
  });
  if (level) {
    out.plane = BottomPlane{pts.front().depth_m, 0.0, 0.0};
    return out;
  }
  // About the points' centroid, so the normal equations stay well scaled
  // far from the origin; 3 points give the exact plane through them.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += Eigen::Vector2d(p.x_m, p.y_m);
  mean /= static_cast<double>(pts.size());
  Eigen::MatrixXd a(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    a.row(static_cast<Eigen::Index>(i)) << 1.0, pts[i].x_m - mean.x(), pts[i].y_m - mean.y();
    b(static_cast<Eigen::Index>(i)) = pts[i].depth_m;
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  out.plane.slope_x = c(1);
  out.plane.slope_y = c(2);
  out.plane.depth0_m = c(0) - c(1) * mean.x() - c(2) * mean.y();
  return out;
}

}  // namespace lblcheck
