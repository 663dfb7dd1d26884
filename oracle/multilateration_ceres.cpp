// The Ceres refinement of the range problem, set up once per ping and reused
// for every start (the closed-form start leaves 3-5 iterations): by default
// ceres::TinySolver on the plain cost; with a robust loss, or when asked
// for, a ceres::Problem with one analytic SizedCostFunction per reply (so a
// robust loss acts on each reply separately), a dense solver, and
// ceres::Covariance at the chosen solution.
#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include <cmath>
#include <memory>

#include "oracle/internal/multilateration_ceres.h"
#include "oracle/internal/multilateration_detail.h"
#include "oracle/internal/range_residual.h"
#include "oracle/internal/tiny_minimise.h"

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

// Relative step size at which LM hands a start over to Newton's method.
constexpr double kLmHandOverTolerance = 1e-8;

// One reply's range residual (range_residual.h) as a Ceres cost function.
template <int D>
class RangeCost final : public ceres::SizedCostFunction<1, D> {
 public:
  explicit RangeCost(const RangeResidual<D>& residual) : residual_(residual) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double* gradient = jacobians != nullptr ? jacobians[0] : nullptr;
    return residual_.evaluate(parameters[0], residuals, gradient);
  }

 private:
  RangeResidual<D> residual_;
};

template <int D>
std::vector<RangeResidual<D>> range_terms(const CentredProblem& p) {
  std::vector<RangeResidual<D>> out(p.beacons_c_m.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = {p.beacons_c_m[i], p.ranges_m[i], p.depth_c_m};
  return out;
}

}  // namespace

struct RangeSolver::Impl {
  Impl(const CentredProblem& p, const OracleOptions& o, LocalSolver local)
      : problem(p),
        options(o),
        // TinySolver has no robust loss: a robust solve keeps ceres::Solve.
        tiny(local == LocalSolver::kTinySolver && o.loss == RobustLoss::kNone),
        terms2(p.dims == 2 ? range_terms<2>(p) : std::vector<RangeResidual<2>>{}),
        terms3(p.dims == 3 ? range_terms<3>(p) : std::vector<RangeResidual<3>>{}) {}

  // The ceres::Problem, built on first use: ceres::Solve's starts, and
  // ceres::Covariance with a robust loss.
  ceres::Problem& ceres_problem() {
    if (ceres) return ceres->problem;
    ceres = std::make_unique<CeresParts>(options);
    ceres->costs.reserve(problem.beacons_c_m.size());
    for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
      if (problem.dims == 2) {
        ceres->costs.push_back(std::make_unique<RangeCost<2>>(terms2[i]));
      } else {
        ceres->costs.push_back(std::make_unique<RangeCost<3>>(terms3[i]));
      }
      ceres->problem.AddResidualBlock(ceres->costs.back().get(), ceres->loss.get(), params);
    }
    return ceres->problem;
  }

  void set_params(const Vec3& pos_c_m) {
    for (int k = 0; k < problem.dims; ++k) params[k] = pos_c_m[k];
  }
  Vec3 get_params() const {
    Vec3 out(params[0], params[1], problem.dims == 3 ? params[2] : problem.depth_c_m);
    return out;
  }

  // Minimises from params (in place) with the chosen solver; a start that
  // runs out of iterations while still descending (a curved valley near a
  // beacon, with a late reply) is resumed from where it stopped.
  LocalRun minimise() {
    if (tiny) return minimise_tiny();
    ceres::Problem& ceres_problem = this->ceres_problem();
    const ceres::Solver::Options solver_options = make_solver_options(options);
    ceres::Solver::Summary summary;
    LocalRun run;
    for (int round = 0; round < kSolveRounds; ++round) {
      ceres::Solve(solver_options, &ceres_problem, &summary);
      run.iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
      if (summary.termination_type != ceres::NO_CONVERGENCE) break;
    }
    run.converged = summary.termination_type == ceres::CONVERGENCE ||
                    summary.termination_type == ceres::USER_SUCCESS;
    run.out_of_iterations = summary.termination_type == ceres::NO_CONVERGENCE;
    if (!run.converged) run.message = summary.message;
    return run;
  }

  LocalRun tiny_run(double parameter_tolerance, int rounds) {
    return problem.dims == 2 ? tiny_minimise<RangeResidual<2>, 2>(terms2, params, 2, options,
                                                                  parameter_tolerance, rounds)
                             : tiny_minimise<RangeResidual<3>, 3>(terms3, params, 3, options,
                                                                  parameter_tolerance, rounds);
  }

  // With a large residual (a late reply) Gauss-Newton, and so LM, converges
  // only linearly, and ceres::Solve stops where the relative cost change
  // drops below its tolerance, up to microns (in a curved valley, a tenth
  // of a millimetre) short of the minimum. Here LM stops early instead, or
  // after each round of iterations, and Newton's method with the exact
  // Hessian finishes quadratically, at the minimum itself (to the rounding
  // of the cost); where that Hessian is not positive definite (a saddle, a
  // flat direction) LM carries on.
  LocalRun minimise_tiny() {
    LocalRun run;
    for (int round = 0; round < kSolveRounds; ++round) {
      const LocalRun loose = tiny_run(kLmHandOverTolerance, 1);
      run.iterations += loose.iterations;
      if (!loose.converged && !loose.out_of_iterations) {  // not even the start evaluates
        run.message = loose.message;
        return run;
      }
      Vec3 pos_c_m = get_params();
      if (newton_polish(problem, pos_c_m)) {
        set_params(pos_c_m);
        run.converged = true;
        return run;
      }
      if (loose.converged) {
        const LocalRun tight = tiny_run(kTightParameterTolerance, kSolveRounds - round);
        run.iterations += tight.iterations;
        run.converged = tight.converged;
        run.out_of_iterations = tight.out_of_iterations;
        run.message = tight.message;
        return run;
      }
      run.message = loose.message;
    }
    run.out_of_iterations = true;
    return run;
  }

  struct CeresParts {
    explicit CeresParts(const OracleOptions& o)
        : loss(make_loss(o)), problem(make_problem_options()) {}
    std::unique_ptr<ceres::LossFunction> loss;
    std::vector<std::unique_ptr<ceres::CostFunction>> costs;
    ceres::Problem problem;  // last: refers to costs and loss
  };

  const CentredProblem& problem;
  const OracleOptions& options;
  const bool tiny;
  const std::vector<RangeResidual<2>> terms2;
  const std::vector<RangeResidual<3>> terms3;
  double params[3] = {0.0, 0.0, 0.0};  // outlives ceres (declared before it)
  std::unique_ptr<CeresParts> ceres;
};

RangeSolver::RangeSolver(const CentredProblem& problem, const OracleOptions& options,
                         LocalSolver local)
    : impl_(new Impl(problem, options, local)) {}

RangeSolver::~RangeSolver() {
  delete impl_;
}

Refined RangeSolver::solve(const Vec3& start_c_m) {
  impl_->set_params(start_c_m);
  const LocalRun run = impl_->minimise();
  Refined out;
  out.iterations = run.iterations;
  out.pos_c_m = impl_->get_params();
  out.converged = run.converged;
  if (run.out_of_iterations && impl_->options.loss == RobustLoss::kNone) {
    // Still descending: the exact Hessian finishes the plain least squares.
    Vec3 pos_c_m = out.pos_c_m;
    if (newton_polish(impl_->problem, pos_c_m)) {
      out.pos_c_m = pos_c_m;
      out.converged = true;
    }
  }
  if (!out.converged) out.message = run.message;
  for (double r : range_residuals_m(impl_->problem, out.pos_c_m)) out.sum_sq_m2 += r * r;
  if (!std::isfinite(out.sum_sq_m2) || !out.pos_c_m.allFinite()) {
    out.converged = false;
    out.message = "the solution is not finite";
  }
  return out;
}

std::optional<Eigen::Matrix3d> RangeSolver::covariance_m2(const Vec3& pos_c_m) {
  if (impl_->tiny) return jacobian_covariance_m2(impl_->problem, pos_c_m);
  impl_->set_params(pos_c_m);
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.num_threads = 1;
  co.apply_loss_function = true;
  ceres::Covariance covariance(co);
  const double* block = impl_->params;
  const std::vector<std::pair<const double*, const double*>> blocks{{block, block}};
  if (!covariance.Compute(blocks, &impl_->ceres_problem())) return std::nullopt;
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
