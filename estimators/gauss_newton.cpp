#include "estimators/internal/gauss_newton.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace lblcheck::estimators {
namespace {

// Rows with the vehicle exactly on a beacon have no direction; they are
// skipped rather than dividing by zero.
constexpr double kOnBeaconM = 1e-12;

struct Normal {
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
  Eigen::Vector3d jtf = Eigen::Vector3d::Zero();
};

Normal normal_equations(const CentredProblem& p, const Vec3& q) {
  Normal n;
  for (int i = 0; i < p.count; ++i) {
    const Vec3 d = q - p.beacon_local_m[i];
    const double dist = d.norm();
    if (dist < kOnBeaconM) continue;
    Vec3 row = d / dist;
    if (p.depth_known) row.z() = 0.0;
    const double f = dist - p.range_m[i];
    n.jtj += row * row.transpose();
    n.jtf += row * f;
  }
  return n;
}

// Pseudo-inverse of a symmetric positive semi-definite matrix: eigenvalues
// below a relative threshold are treated as zero (minimum-norm steps).
Eigen::Matrix3d pseudo_inverse(const Eigen::Matrix3d& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
  const Eigen::Vector3d lambda = eig.eigenvalues();
  const double cutoff = 1e-12 * std::max(lambda.maxCoeff(), 0.0);
  Eigen::Vector3d inv = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (lambda(k) > cutoff && lambda(k) > 0.0) inv(k) = 1.0 / lambda(k);
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

double cost(const CentredProblem& p, const Vec3& q) {
  double sum = 0.0;
  for (int i = 0; i < p.count; ++i) {
    const double f = (q - p.beacon_local_m[i]).norm() - p.range_m[i];
    sum += f * f;
  }
  return sum;
}

}  // namespace

Vec3 gauss_newton_step(const CentredProblem& p, const Vec3& q) {
  const Normal n = normal_equations(p, q);
  return -pseudo_inverse(n.jtj) * n.jtf;
}

double range_rms_m(const CentredProblem& p, const Vec3& q) {
  return p.count > 0 ? std::sqrt(cost(p, q) / p.count) : 0.0;
}

GaussNewtonResult gauss_newton(const CentredProblem& p, const Vec3& start_local_m,
                               const GaussNewtonSettings& settings) {
  GaussNewtonResult r;
  Vec3 q = start_local_m;
  if (p.depth_known) q.z() = p.z_local_m;
  double current = cost(p, q);
  for (int it = 0; it < settings.max_iterations; ++it) {
    const Vec3 step = gauss_newton_step(p, q);
    const double step_m = step.norm();
    if (it == 0) r.first_step_m = step_m;
    r.iterations = it + 1;
    if (!std::isfinite(step_m)) break;
    // Backtracking: accept the first of step, step/2, ... that does not raise the cost.
    double scale = 1.0;
    Vec3 next = q + step;
    double next_cost = cost(p, next);
    for (int halving = 0; halving < 30 && next_cost > current; ++halving) {
      scale *= 0.5;
      next = q + scale * step;
      next_cost = cost(p, next);
    }
    if (next_cost <= current) {
      q = next;
      current = next_cost;
    }
    if (step_m * scale < settings.step_tolerance_m || next_cost > current) {
      r.converged = true;
      break;
    }
  }
  r.pos_local_m = q;
  for (int i = 0; i < p.count; ++i)
    r.residual_m[i] = (q - p.beacon_local_m[i]).norm() - p.range_m[i];
  r.rms_m = range_rms_m(p, q);
  r.normal_inverse = pseudo_inverse(normal_equations(p, q).jtj);
  return r;
}

}  // namespace lblcheck::estimators
