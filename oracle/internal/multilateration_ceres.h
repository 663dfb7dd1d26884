// Ceres set-up shared by the full and the mirror-symmetric range problems of
// the multilateration oracle (internal).
#pragma once

#include <ceres/ceres.h>

#include <memory>

#include "oracle/multilateration.h"

namespace lblcheck::mlat {

// Solves per start at most (each of max_iterations): one that runs out of
// iterations while still descending is resumed from where it stopped.
constexpr int kSolveRounds = 4;

// Dense, single-threaded, silent, with tolerances tight enough for
// micrometre fixes from exact replies.
ceres::Solver::Options make_solver_options(const OracleOptions& options);
// The problem borrows cost and loss functions (they live beside it).
ceres::Problem::Options make_problem_options();
// nullptr for RobustLoss::kNone.
std::unique_ptr<ceres::LossFunction> make_loss(const OracleOptions& options);

}  // namespace lblcheck::mlat
