// The mirror-symmetric range problem for degenerate geometry (two replies or
// collinear beacons at known depth; coplanar beacons without depth). There
// every solution p has a mirror p' about the beacons' line/plane with the
// same ranges, and along the normal the cost is flat to second order at the
// plane, so Ceres crawls (and fails to converge) when the vehicle is on or
// near it: exactly the paper's case of vehicle and beacons at mid-water.
// Solving for u = t^2 (t = distance from the line/plane) instead makes the
// problem smooth: |p - q_i|^2 = |a - a_i|^2 + u (+ known vertical offset^2),
// and both mirror solutions are a +- sqrt(u) n. u is solved free first (an
// active bound u >= 0 makes Ceres' projected LM crawl); if it comes out
// negative the spheres do not reach off the plane and u is re-solved held at 0.
#include <cmath>

#include "oracle/internal/multilateration_ceres.h"
#include "oracle/internal/multilateration_detail.h"

namespace lblcheck::mlat {
namespace {

// D parameters: D - 1 in-span coordinates a, then u (squared offset from the line/plane).
template <int D>
class SymmetricRangeCost final : public ceres::SizedCostFunction<1, D> {
 public:
  // beacon_a: in-span coordinates of the beacon; fixed_sq_m2: the squared
  // distance that does not depend on the solution (its own tiny offset from
  // the plane, and the vertical offset to the known depth in 2-D).
  SymmetricRangeCost(const Eigen::Matrix<double, D - 1, 1>& beacon_a, double fixed_sq_m2,
                     double range_m)
      : beacon_a_(beacon_a), fixed_sq_m2_(fixed_sq_m2), range_m_(range_m) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* p = parameters[0];
    double sq = fixed_sq_m2_ + p[D - 1];
    for (int k = 0; k < D - 1; ++k) sq += (p[k] - beacon_a_[k]) * (p[k] - beacon_a_[k]);
    if (sq < 0.0) return false;  // an imaginary distance: Ceres rejects the step
    const double dist_m = std::sqrt(sq);
    residuals[0] = dist_m - range_m_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int k = 0; k < D - 1; ++k)
        jacobians[0][k] = dist_m > 0.0 ? (p[k] - beacon_a_[k]) / dist_m : 0.0;
      jacobians[0][D - 1] = dist_m > 0.0 ? 0.5 / dist_m : 0.0;
    }
    return std::isfinite(residuals[0]);
  }

 private:
  Eigen::Matrix<double, D - 1, 1> beacon_a_;
  double fixed_sq_m2_;
  double range_m_;
};

template <int D>
Refined solve_symmetric(const CentredProblem& problem, const BeaconGeometry& geometry,
                        const Vec3& start_c_m, const OracleOptions& options) {
  using VecA = Eigen::Matrix<double, D - 1, 1>;
  const Eigen::Vector3d normal = geometry.weakest_direction();
  const auto in_span = [&](const Vec3& v) {
    VecA a;
    for (int k = 0; k < D - 1; ++k) a[k] = geometry.directions.col(k).dot(v);
    return a;
  };
  const auto solved = [&](const Vec3& v) {  // the solved coordinates only
    Vec3 out = v;
    if (D == 2) out.z() = 0.0;
    return out;
  };
  double params[D];  // outlives the problem that refers to it
  const std::unique_ptr<ceres::LossFunction> loss = make_loss(options);
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  ceres::Problem ceres_problem(make_problem_options());
  const VecA a0 = in_span(solved(start_c_m));
  for (int k = 0; k < D - 1; ++k) params[k] = a0[k];
  params[D - 1] = std::pow(normal.dot(solved(start_c_m)), 2);
  for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
    const Vec3 q = solved(problem.beacons_c_m[i]);
    double fixed_sq = std::pow(normal.dot(q), 2);
    if (D == 2) fixed_sq += std::pow(problem.depth_c_m - problem.beacons_c_m[i].z(), 2);
    costs.push_back(
        std::make_unique<SymmetricRangeCost<D>>(in_span(q), fixed_sq, problem.ranges_m[i]));
    ceres_problem.AddResidualBlock(costs.back().get(), loss.get(), params);
  }
  const ceres::Solver::Options solver_options = make_solver_options(options);
  ceres::Solver::Summary summary;
  int iterations = 0;
  const auto solve = [&] {
    for (int round = 0; round < kSolveRounds; ++round) {
      ceres::Solve(solver_options, &ceres_problem, &summary);
      iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
      if (summary.termination_type != ceres::NO_CONVERGENCE) break;
    }
  };
  solve();
  if (params[D - 1] < 0.0) {
    params[D - 1] = 0.0;
    ceres_problem.SetManifold(params,
                              new ceres::SubsetManifold(D, {D - 1}));  // owned by the problem
    solve();
  }

  Refined out;
  Vec3 pos = Vec3::Zero();
  for (int k = 0; k < D - 1; ++k) pos += params[k] * geometry.directions.col(k);
  pos += std::sqrt(std::max(params[D - 1], 0.0)) * normal;
  if (D == 2) pos.z() = problem.depth_c_m;
  out.pos_c_m = pos;
  out.converged = summary.termination_type == ceres::CONVERGENCE ||
                  summary.termination_type == ceres::USER_SUCCESS;
  if (!out.converged) out.message = summary.message;
  out.iterations = iterations;
  for (double r : range_residuals_m(problem, out.pos_c_m)) out.sum_sq_m2 += r * r;
  if (!std::isfinite(out.sum_sq_m2) || !out.pos_c_m.allFinite()) {
    out.converged = false;
    out.message = "the solution is not finite";
  }
  return out;
}

}  // namespace

Refined solve_mirror_symmetric(const CentredProblem& problem, const BeaconGeometry& geometry,
                               const Vec3& start_c_m, const OracleOptions& options) {
  return problem.dims == 2 ? solve_symmetric<2>(problem, geometry, start_c_m, options)
                           : solve_symmetric<3>(problem, geometry, start_c_m, options);
}

}  // namespace lblcheck::mlat
