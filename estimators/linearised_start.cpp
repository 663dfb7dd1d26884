#include "estimators/internal/linearised_start.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace lblcheck::estimators {
namespace {

bool is_flat(double smallest_eigenvalue, double largest_eigenvalue, int count) {
  const double spread_m = std::sqrt(std::max(smallest_eigenvalue, 0.0) / count);
  const double extent_m = std::sqrt(std::max(largest_eigenvalue, 0.0) / count);
  return spread_m < std::max(kFlatnessFloorM, kFlatnessRatio * extent_m);
}

}  // namespace

LinearStart linearised_start_2d(const CentredProblem& p) {
  // Horizontal beacon positions are centred (their mean is the origin), so the
  // differenced equations are  -2 b_i . q = c_i - mean(c),  c_i = rho_i^2 - |b_i|^2,
  // with rho_i^2 = r_i^2 - (z - z_i)^2 the squared horizontal range.
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  double mean_c = 0.0;
  std::array<double, LBLCHECK_MAX_BEACONS> c{};
  for (int i = 0; i < p.count; ++i) {
    const Vec3& b = p.beacon_local_m[i];
    const double dz = p.z_local_m - b.z();
    c[i] = p.range_m[i] * p.range_m[i] - dz * dz - b.head<2>().squaredNorm();
    mean_c += c[i] / p.count;
  }
  for (int i = 0; i < p.count; ++i) {
    const Eigen::Vector2d b = p.beacon_local_m[i].head<2>();
    scatter += b * b.transpose();
    rhs += -0.5 * b * (c[i] - mean_c);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  eig.computeDirect(scatter);
  LinearStart start;
  start.spread_m = std::sqrt(std::max(eig.eigenvalues()(0), 0.0) / p.count);
  if (p.count < 3 || is_flat(eig.eigenvalues()(0), eig.eigenvalues()(1), p.count)) return start;
  const Eigen::Vector2d q = scatter.ldlt().solve(rhs);
  start.kind = StartKind::kUnique;
  start.pos_local_m = Vec3(q.x(), q.y(), p.z_local_m);
  return start;
}

LinearStart linearised_start_3d(const CentredProblem& p) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i = 0; i < p.count; ++i)
    scatter += p.beacon_local_m[i] * p.beacon_local_m[i].transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  LinearStart start;
  if (p.count < 3 || is_flat(lambda(1), lambda(2), p.count)) {
    start.spread_m = std::sqrt(std::max(lambda(1), 0.0) / p.count);
    return start;  // collinear: no fix in 3-D either
  }
  std::array<double, LBLCHECK_MAX_BEACONS> c{};
  double mean_c = 0.0;
  for (int i = 0; i < p.count; ++i) {
    c[i] = p.range_m[i] * p.range_m[i] - p.beacon_local_m[i].squaredNorm();
    mean_c += c[i] / p.count;
  }
  if (p.count >= 4 && !is_flat(lambda(0), lambda(2), p.count)) {
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int i = 0; i < p.count; ++i) rhs += -0.5 * p.beacon_local_m[i] * (c[i] - mean_c);
    start.kind = StartKind::kUnique;
    start.pos_local_m = scatter.ldlt().solve(rhs);
    start.spread_m = std::sqrt(std::max(lambda(0), 0.0) / p.count);
    return start;
  }
  // Coplanar: solve in the plane (basis e1, e2), then the height h above it
  // from the mean of r_i^2 - |in-plane offset|^2; the roots are +-h along the normal.
  const Vec3 normal = eig.eigenvectors().col(0);
  const Vec3 e1 = eig.eigenvectors().col(1);
  const Vec3 e2 = eig.eigenvectors().col(2);
  Eigen::Matrix2d scatter2 = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs2 = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, LBLCHECK_MAX_BEACONS> u{};
  double mean_c2 = 0.0;
  for (int i = 0; i < p.count; ++i) {
    u[i] = Eigen::Vector2d(p.beacon_local_m[i].dot(e1), p.beacon_local_m[i].dot(e2));
    c[i] = p.range_m[i] * p.range_m[i] - u[i].squaredNorm();
    mean_c2 += c[i] / p.count;
  }
  for (int i = 0; i < p.count; ++i) {
    scatter2 += u[i] * u[i].transpose();
    rhs2 += -0.5 * u[i] * (c[i] - mean_c2);
  }
  const Eigen::Vector2d q = scatter2.ldlt().solve(rhs2);
  double h2 = 0.0;
  for (int i = 0; i < p.count; ++i)
    h2 += (p.range_m[i] * p.range_m[i] - (q - u[i]).squaredNorm()) / p.count;
  const double h = std::sqrt(std::max(h2, 0.0));  // ranges too short to meet: in the plane
  const Vec3 in_plane = q.x() * e1 + q.y() * e2;
  start.kind = StartKind::kTwoRoots;
  start.pos_local_m = in_plane + h * normal;
  start.mirror_local_m = in_plane - h * normal;
  start.spread_m = std::sqrt(std::max(lambda(0), 0.0) / p.count);
  return start;
}

}  // namespace lblcheck::estimators
