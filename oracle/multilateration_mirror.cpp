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
#include <memory>
#include <vector>

#include "oracle/internal/multilateration_ceres.h"
#include "oracle/internal/multilateration_detail.h"
#include "oracle/internal/range_residual.h"
#include "oracle/internal/tiny_minimise.h"

namespace lblcheck::mlat {
namespace {

// One reply's symmetric residual (range_residual.h) as a Ceres cost function.
template <int D>
class SymmetricRangeCost final : public ceres::SizedCostFunction<1, D> {
 public:
  explicit SymmetricRangeCost(const SymmetricRangeResidual<D>& residual) : residual_(residual) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double* gradient = jacobians != nullptr ? jacobians[0] : nullptr;
    return residual_.evaluate(parameters[0], residuals, gradient);
  }

 private:
  SymmetricRangeResidual<D> residual_;
};

// ceres::Solve on the symmetric problem from params (in place): u free,
// then, if it came out negative, held at 0.
template <int D>
LocalRun minimise_with_problem(const std::vector<SymmetricRangeResidual<D>>& terms, double* params,
                               const OracleOptions& options) {
  const std::unique_ptr<ceres::LossFunction> loss = make_loss(options);
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  ceres::Problem ceres_problem(make_problem_options());
  for (const auto& term : terms) {
    costs.push_back(std::make_unique<SymmetricRangeCost<D>>(term));
    ceres_problem.AddResidualBlock(costs.back().get(), loss.get(), params);
  }
  const ceres::Solver::Options solver_options = make_solver_options(options);
  ceres::Solver::Summary summary;
  LocalRun run;
  const auto solve = [&] {
    for (int round = 0; round < kSolveRounds; ++round) {
      ceres::Solve(solver_options, &ceres_problem, &summary);
      run.iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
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
  run.converged = summary.termination_type == ceres::CONVERGENCE ||
                  summary.termination_type == ceres::USER_SUCCESS;
  if (!run.converged) run.message = summary.message;
  return run;
}

// The symmetric residual with u in units of length_m metres. In m^2 its
// gradient (1 / 2 rho) is small beside the in-span ones, and TinySolver's
// absolute gradient tolerance would end a run with u still far from its
// minimum (a vehicle on the plane given two mirror solutions, not one).
template <int D>
struct LengthScaledU {
  SymmetricRangeResidual<D> residual;
  double length_m = 1.0;

  bool evaluate(const double* p, double* r, double* gradient) const {
    double q[D];
    for (int k = 0; k < D; ++k) q[k] = p[k];
    q[D - 1] *= length_m;
    if (!residual.evaluate(q, r, gradient)) return false;
    if (gradient != nullptr) gradient[D - 1] *= length_m;
    return true;
  }
};

// The same with ceres::TinySolver (the held u: a solve of the in-span
// coordinates alone).
template <int D>
LocalRun minimise_tiny(const std::vector<SymmetricRangeResidual<D>>& terms, double length_m,
                       double* params, const OracleOptions& options) {
  std::vector<LengthScaledU<D>> scaled(terms.size());
  for (size_t i = 0; i < terms.size(); ++i) scaled[i] = {terms[i], length_m};
  params[D - 1] /= length_m;
  LocalRun run = tiny_minimise<LengthScaledU<D>, D>(scaled, params, D, options);
  if (params[D - 1] < 0.0) {
    params[D - 1] = 0.0;
    const int before = run.iterations;
    run = tiny_minimise<LengthScaledU<D>, D - 1>(scaled, params, D, options);
    run.iterations += before;
  }
  params[D - 1] *= length_m;
  return run;
}

template <int D>
Refined solve_symmetric(const CentredProblem& problem, const BeaconGeometry& geometry,
                        const Vec3& start_c_m, const OracleOptions& options, LocalSolver local) {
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
  const VecA a0 = in_span(solved(start_c_m));
  for (int k = 0; k < D - 1; ++k) params[k] = a0[k];
  params[D - 1] = std::pow(normal.dot(solved(start_c_m)), 2);
  std::vector<SymmetricRangeResidual<D>> terms(problem.beacons_c_m.size());
  for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
    const Vec3 q = solved(problem.beacons_c_m[i]);
    double fixed_sq = std::pow(normal.dot(q), 2);
    if (D == 2) fixed_sq += std::pow(problem.depth_c_m - problem.beacons_c_m[i].z(), 2);
    terms[i] = {in_span(q), fixed_sq, problem.ranges_m[i]};
  }
  // TinySolver has no robust loss: a robust solve keeps ceres::Solve.
  const bool tiny = local == LocalSolver::kTinySolver && options.loss == RobustLoss::kNone;
  const LocalRun run = tiny ? minimise_tiny<D>(terms, problem.scale_m, params, options)
                            : minimise_with_problem<D>(terms, params, options);

  Refined out;
  Vec3 pos = Vec3::Zero();
  for (int k = 0; k < D - 1; ++k) pos += params[k] * geometry.directions.col(k);
  pos += std::sqrt(std::max(params[D - 1], 0.0)) * normal;
  if (D == 2) pos.z() = problem.depth_c_m;
  out.pos_c_m = pos;
  out.converged = run.converged;
  if (!out.converged) out.message = run.message;
  out.iterations = run.iterations;
  for (double r : range_residuals_m(problem, out.pos_c_m)) out.sum_sq_m2 += r * r;
  if (!std::isfinite(out.sum_sq_m2) || !out.pos_c_m.allFinite()) {
    out.converged = false;
    out.message = "the solution is not finite";
  }
  return out;
}

}  // namespace

Refined solve_mirror_symmetric(const CentredProblem& problem, const BeaconGeometry& geometry,
                               const Vec3& start_c_m, const OracleOptions& options,
                               LocalSolver local) {
  return problem.dims == 2 ? solve_symmetric<2>(problem, geometry, start_c_m, options, local)
                           : solve_symmetric<3>(problem, geometry, start_c_m, options, local);
}

}  // namespace lblcheck::mlat
