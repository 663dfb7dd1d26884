// Newton's method with the exact Hessian, for a start Ceres leaves still
// descending. With a large residual close to a beacon (a late reply while the
// vehicle is near another beacon) the cost's second-order term e_i / d_i
// dominates and Gauss-Newton, which drops it, converges only linearly along
// a curved valley; the exact Hessian converges quadratically there.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "oracle/internal/multilateration_detail.h"

namespace lblcheck::mlat {

bool newton_polish(const CentredProblem& problem, Vec3& pos_c_m) {
  const int d = problem.dims;
  double cost_m2 = sum_sq_residuals_m2(problem, pos_c_m);
  for (int it = 0; it < 100; ++it) {
    Eigen::Matrix3d hess = Eigen::Matrix3d::Zero();
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
      Vec3 diff = pos_c_m - problem.beacons_c_m[i];
      if (d == 2) diff.z() = problem.depth_c_m - problem.beacons_c_m[i].z();
      const double dist_m = diff.norm();
      if (!(dist_m > 0.0)) return false;  // on a beacon: no Hessian
      const double e_m = dist_m - problem.ranges_m[i];
      Eigen::Vector3d h = diff / dist_m;
      if (d == 2) h.z() = 0.0;
      Eigen::Matrix3d flat = -h * h.transpose();
      flat.diagonal().head(d).array() += 1.0;
      hess += 2.0 * (h * h.transpose() + e_m / dist_m * flat);
      grad += 2.0 * e_m * h;
    }
    if (d == 2) hess(2, 2) = 1.0;
    // Only at a minimum (positive definite Hessian) is Newton's step downhill.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(hess);
    if (!(eig.eigenvalues()[0] > 0.0)) return false;
    const Eigen::Vector3d step = -hess.ldlt().solve(grad);
    double t = 1.0;
    bool moved = false;
    for (int halving = 0; halving < 40; ++halving, t *= 0.5) {
      Vec3 trial = pos_c_m + t * step;
      if (d == 2) trial.z() = problem.depth_c_m;
      const double trial_m2 = sum_sq_residuals_m2(problem, trial);
      if (trial_m2 <= cost_m2) {
        moved = trial_m2 < cost_m2;
        pos_c_m = trial;
        cost_m2 = trial_m2;
        break;
      }
    }
    // Converged: the step is at the rounding floor of the position.
    if (!moved || (t * step).norm() <= 1e-12 * problem.scale_m) return true;
  }
  return false;
}

}  // namespace lblcheck::mlat
