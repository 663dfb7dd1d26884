// The Ceres refinement of the range problem: one analytic SizedCostFunction
// per reply (so a robust loss acts on each reply separately), a dense solver,
// and ceres::Covariance at the chosen solution. Set up once per ping and
// reused for every start; the closed-form start leaves 3-5 iterations.
#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include <cmath>
#include <memory>

#include "oracle/internal/multilateration_ceres.h"
#include "oracle/internal/multilateration_detail.h"

namespace lblcheck::mlat {

ceres::Solver::Options make_solver_options(const OracleOptions& options) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.minimizer_progress_to_stdout = false;
  o.logging_type = ceres::SILENT;
  o.num_threads = 1;
  o.max_num_iterations = options.max_iterations;
  // Tight: exact replies must give the fix to well under a micrometre, and
  // the start is already close, so tightness costs an iteration or two. The
  // function tolerance sits just above the rounding floor of the cost (about
  // 1e-15 relative): lower, LM only rejects noise steps until the parameter
  // tolerance ends it; higher, a weakly observed direction (vertical outside
  // the array, where Gauss-Newton converges only linearly on noisy replies)
  // stops early by tens of microns and the fix depends on the beacon order.
  o.function_tolerance = 1e-13;
  o.gradient_tolerance = 1e-12;
  o.parameter_tolerance = 1e-12;
  return o;
}

ceres::Problem::Options make_problem_options() {
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  o.disable_all_safety_checks = true;  // the blocks are built right here
  return o;
}

std::unique_ptr<ceres::LossFunction> make_loss(const OracleOptions& options) {
  switch (options.loss) {
    case RobustLoss::kHuber:
      return std::make_unique<ceres::HuberLoss>(options.loss_scale_m);
    case RobustLoss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(options.loss_scale_m);
    case RobustLoss::kNone:
      break;
  }
  return nullptr;
}

namespace {

// Residual |p - beacon| - range; D = 2 solves (x, y) at the known depth.
template <int D>
class RangeCost final : public ceres::SizedCostFunction<1, D> {
 public:
  RangeCost(const Vec3& beacon_c_m, double range_m, double depth_c_m)
      : beacon_c_m_(beacon_c_m), range_m_(range_m), depth_c_m_(depth_c_m) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* p = parameters[0];
    double d[3] = {p[0] - beacon_c_m_.x(), p[1] - beacon_c_m_.y(), 0.0};
    if constexpr (D == 3) {
      d[2] = p[2] - beacon_c_m_.z();
    } else {
      d[2] = depth_c_m_ - beacon_c_m_.z();
    }
    const double dist_m = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    residuals[0] = dist_m - range_m_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      // At the beacon itself the range has no gradient (a cone tip); zero is
      // the subgradient that lets the other replies decide.
      for (int k = 0; k < D; ++k) jacobians[0][k] = dist_m > 0.0 ? d[k] / dist_m : 0.0;
    }
    return std::isfinite(residuals[0]);
  }

 private:
  Vec3 beacon_c_m_;
  double range_m_;
  double depth_c_m_;
};

}  // namespace

struct RangeSolver::Impl {
  Impl(const CentredProblem& p, const OracleOptions& options)
      : problem(p),
        solver_options(make_solver_options(options)),
        loss(make_loss(options)),
        ceres_problem(make_problem_options()) {
    costs.reserve(p.beacons_c_m.size());
    for (size_t i = 0; i < p.beacons_c_m.size(); ++i) {
      if (p.dims == 2) {
        costs.push_back(
            std::make_unique<RangeCost<2>>(p.beacons_c_m[i], p.ranges_m[i], p.depth_c_m));
      } else {
        costs.push_back(
            std::make_unique<RangeCost<3>>(p.beacons_c_m[i], p.ranges_m[i], p.depth_c_m));
      }
      ceres_problem.AddResidualBlock(costs.back().get(), loss.get(), params);
    }
  }

  void set_params(const Vec3& pos_c_m) {
    for (int k = 0; k < problem.dims; ++k) params[k] = pos_c_m[k];
  }
  Vec3 get_params() const {
    Vec3 out(params[0], params[1], problem.dims == 3 ? params[2] : problem.depth_c_m);
    return out;
  }

  const CentredProblem& problem;
  ceres::Solver::Options solver_options;
  std::unique_ptr<ceres::LossFunction> loss;
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  double params[3] = {0.0, 0.0, 0.0};
  ceres::Problem ceres_problem;  // last: refers to costs, loss and params
};

RangeSolver::RangeSolver(const CentredProblem& problem, const OracleOptions& options)
    : impl_(new Impl(problem, options)) {}

RangeSolver::~RangeSolver() {
  delete impl_;
}

Refined RangeSolver::solve(const Vec3& start_c_m) {
  impl_->set_params(start_c_m);
  ceres::Solver::Summary summary;
  Refined out;
  // A start that runs out of iterations still descending (a curved valley
  // near a beacon, with a late reply) is resumed from where it stopped.
  for (int round = 0; round < kSolveRounds; ++round) {
    ceres::Solve(impl_->solver_options, &impl_->ceres_problem, &summary);
    out.iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
    if (summary.termination_type != ceres::NO_CONVERGENCE) break;
  }
  out.pos_c_m = impl_->get_params();
  out.converged = summary.termination_type == ceres::CONVERGENCE ||
                  summary.termination_type == ceres::USER_SUCCESS;
  if (summary.termination_type == ceres::NO_CONVERGENCE && !impl_->loss) {
    // Still descending: the exact Hessian finishes the plain least squares.
    Vec3 pos_c_m = out.pos_c_m;
    if (newton_polish(impl_->problem, pos_c_m)) {
      out.pos_c_m = pos_c_m;
      out.converged = true;
    }
  }
  if (!out.converged) out.message = summary.message;
  for (double r : range_residuals_m(impl_->problem, out.pos_c_m)) out.sum_sq_m2 += r * r;
  if (!std::isfinite(out.sum_sq_m2) || !out.pos_c_m.allFinite()) {
    out.converged = false;
    out.message = "the solution is not finite";
  }
  return out;
}

std::optional<Eigen::Matrix3d> RangeSolver::ceres_covariance_m2(const Vec3& pos_c_m) {
  impl_->set_params(pos_c_m);
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.num_threads = 1;
  co.apply_loss_function = true;
  ceres::Covariance covariance(co);
  const double* block = impl_->params;
  const std::vector<std::pair<const double*, const double*>> blocks{{block, block}};
  if (!covariance.Compute(blocks, &impl_->ceres_problem)) return std::nullopt;
  const int d = impl_->problem.dims;
  double values[9] = {0.0};
  if (!covariance.GetCovarianceBlock(block, block, values)) return std::nullopt;
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  const double sigma2 = impl_->problem.range_sigma_m * impl_->problem.range_sigma_m;
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) out(r, c) = values[r * d + c] * sigma2;  // row-major block
  if (!out.allFinite()) return std::nullopt;
  return out;
}

}  // namespace lblcheck::mlat
