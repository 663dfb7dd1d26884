// Gauss-Newton on the slant ranges, f_i = |q - b_i| - r_i, in the centred
// frame; with the depth known only x and y move. Steps that would raise the
// cost are halved (a plain backtracking line search) so that a start far
// from the answer cannot make it diverge; rank-deficient normal equations
// (the vehicle in the plane of coplanar beacons) take the minimum-norm step.
#pragma once

#include <Eigen/Core>

#include "estimators/internal/centred_problem.h"

namespace lblcheck::estimators {

struct GaussNewtonSettings {
  int max_iterations = 30;
  double step_tolerance_m = 1e-10;  // converged when a step is shorter than this
};

struct GaussNewtonResult {
  Vec3 pos_local_m = Vec3::Zero();
  bool converged = false;
  int iterations = 0;
  double first_step_m = 0.0;  // length of the first step (before the line search)
  double rms_m = 0.0;         // residual RMS at the end
  std::array<double, LBLCHECK_MAX_BEACONS> residual_m{};
  // Pseudo-inverse of J^T J at the end (m^2 per m^2 of range variance); the
  // z row and column are zero when the depth is known.
  Eigen::Matrix3d normal_inverse = Eigen::Matrix3d::Zero();
};

GaussNewtonResult gauss_newton(const CentredProblem& problem, const Vec3& start_local_m,
                               const GaussNewtonSettings& settings);

// One undamped Gauss-Newton step from q (local frame), minimum-norm when the
// normal equations are singular; for estimators that run their own loop.
Vec3 gauss_newton_step(const CentredProblem& problem, const Vec3& q_local_m);

// Residual RMS of the ranges at a point (local frame).
double range_rms_m(const CentredProblem& problem, const Vec3& pos_local_m);

}  // namespace lblcheck::estimators
