// Levenberg-Marquardt on a handful of replies with ceres::TinySolver
// (internal): Ceres' own solver for small dense problems, fixed-size and
// without the set-up, timers and allocations of ceres::Solve, which cost
// several times the arithmetic of a 2- or 3-parameter fix. Tolerances as
// tight as the ceres::Problem path's (make_solver_options), so both stop at
// the same minimum to the rounding of the cost.
#pragma once

#include <ceres/tiny_solver.h>

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "oracle/internal/multilateration_ceres.h"

namespace lblcheck::mlat {

// How one start's minimisation ended.
struct LocalRun {
  bool converged = false;          // a tolerance was met
  bool out_of_iterations = false;  // still descending when the last round ended
  int iterations = 0;              // LM steps tried, accepted or not, over all rounds
  std::string message;             // why it did not converge
};

// The sum of squares of `terms` (each with evaluate(p, residual, gradient),
// range_residual.h) as a function of the first P of the term's parameters;
// the others are held at their values in `held`.
template <class Term, int P>
class TermsFunctor {
 public:
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = P };

  TermsFunctor(const std::vector<Term>& terms, const double* held, int held_size) : terms_(terms) {
    for (int k = 0; k < held_size && k < 3; ++k) full_[k] = held[k];
  }
  int NumResiduals() const { return static_cast<int>(terms_.size()); }

  // Whether every term can be evaluated at p (TinySolver does not look at a
  // failed first evaluation).
  bool evaluable_at(const double* p) const {
    double full[3] = {full_[0], full_[1], full_[2]};
    for (int k = 0; k < P; ++k) full[k] = p[k];
    for (const Term& term : terms_) {
      double residual = 0.0;
      if (!term.evaluate(full, &residual, nullptr)) return false;
    }
    return true;
  }

  // jacobian: column-major, NumResiduals() x P (TinySolver's layout). A
  // term that cannot be evaluated gives a NaN residual, so TinySolver
  // rejects the step (as ceres::Solve does a failed evaluation).
  bool operator()(const double* p, double* residuals, double* jacobian) const {
    double full[3] = {full_[0], full_[1], full_[2]};
    for (int k = 0; k < P; ++k) full[k] = p[k];
    const int n = NumResiduals();
    bool ok = true;
    for (int i = 0; i < n; ++i) {
      double gradient[3] = {0.0, 0.0, 0.0};
      if (!terms_[i].evaluate(full, &residuals[i], jacobian != nullptr ? gradient : nullptr)) {
        residuals[i] = std::numeric_limits<double>::quiet_NaN();
        ok = false;
      }
      if (jacobian != nullptr)
        for (int k = 0; k < P; ++k) jacobian[i + n * k] = gradient[k];
    }
    return ok;
  }

 private:
  const std::vector<Term>& terms_;
  double full_[3] = {0.0, 0.0, 0.0};
};

// Tight: the rounding floor of the position.
constexpr double kTightParameterTolerance = 1e-12;

// Minimises from params (P values, overwritten with the minimum); a run out
// of iterations is resumed, up to `rounds` runs (kSolveRounds, like the
// Ceres path). parameter_tolerance: the relative step size that ends a run.
template <class Term, int P>
LocalRun tiny_minimise(const std::vector<Term>& terms, double* params, int params_size,
                       const OracleOptions& options,
                       double parameter_tolerance = kTightParameterTolerance,
                       int rounds = kSolveRounds) {
  using Solver = ceres::TinySolver<TermsFunctor<Term, P>>;
  const TermsFunctor<Term, P> functor(terms, params, params_size);
  Solver solver;
  // TinySolver's loop takes max_num_iterations - 1 steps; Ceres' takes max.
  solver.options.max_num_iterations = options.max_iterations + 1;
  solver.options.gradient_tolerance = 1e-12;
  solver.options.parameter_tolerance = parameter_tolerance;
  // Its function and cost tolerances are absolute, in m^2: off, so that the
  // gradient (at the rounding floor of the residuals) or a step at the
  // rounding floor of the position ends the run, wherever the cost is.
  solver.options.function_tolerance = 0.0;
  solver.options.cost_threshold = 0.0;
  typename Solver::Parameters x;
  for (int k = 0; k < P; ++k) x[k] = params[k];
  LocalRun run;
  if (!functor.evaluable_at(x.data())) {
    run.message = "Residual and Jacobian evaluation failed at the start.";
    return run;
  }
  for (int round = 0; round < rounds; ++round) {
    const auto& summary = solver.Solve(functor, &x);
    run.converged = summary.status != Solver::HIT_MAX_ITERATIONS;
    // (Its count ends one past the last step when it runs out.)
    run.iterations += run.converged ? summary.iterations : summary.iterations - 1;
    if (run.converged) break;
  }
  for (int k = 0; k < P; ++k) params[k] = x[k];
  run.out_of_iterations = !run.converged;
  if (!run.converged)
    run.message = "Maximum number of iterations reached. Number of iterations: " +
                  std::to_string(options.max_iterations) + ".";
  return run;
}

}  // namespace lblcheck::mlat
