// Ceres set-up shared by the full and the mirror-symmetric range problems of
// the multilateration oracle (internal).
#pragma once

#include <ceres/ceres.h>

#include <memory>

#include "oracle/multilateration.h"

namespace lblcheck::mlat {

// Dense, single-threaded, silent, with tolerances tight enough for
// micrometre fixes from exact replies.
ceres::Solver::Options make_solver_options(const OracleOptions& options);
// The problem borrows cost and loss functions (they live beside it).
ceres::Problem::Options make_problem_options();
// nullptr for RobustLoss::kNone.
std::unique_ptr<ceres::LossFunction> make_loss(const OracleOptions& options);

}  // namespace lblcheck::mlat
