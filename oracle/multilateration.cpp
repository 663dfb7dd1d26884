// solve_fix: input checks, geometry rank, closed-form start(s), Ceres
// refinement, solution selection and diagnostics, in that order. Data
// failures (no replies, degenerate geometry, no convergence) are statuses.
#include <cmath>
#include <cstdio>
#include <limits>

#include "oracle/internal/multilateration_detail.h"

namespace lblcheck {
namespace {

// Grid starts solved at most, lowest grid cost first.
constexpr int kGridStarts = 8;
// Grids at most, each over what could still cost less than the best so far.
constexpr int kGridRounds = 3;

std::string format_dop(const char* name, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s %.3g", name, v);
  return buf;
}

OracleFix too_few(OracleFix fix, std::string message) {
  fix.termination = OracleTermination::kTooFewReplies;
  fix.geometry = GeometryClass::kInsufficient;
  fix.message = std::move(message);
  return fix;
}

void fill_covariance(OracleFix& fix, const mlat::Dop& dop, mlat::RangeSolver& solver,
                     const mlat::CentredProblem& problem, const Vec3& pos_c_m,
                     const OracleOptions& options) {
  const double sigma2 = problem.range_sigma_m * problem.range_sigma_m;
  if (dop.singular) {
    // Some coordinate is unobservable to first order here: it gets infinite
    // variance (never a misleading zero), the others the pseudo-inverse.
    fix.covariance_m2 = sigma2 * dop.g;
    return;
  }
  if (options.covariance == CovarianceSource::kCeres) {
    if (auto cov = solver.covariance_m2(pos_c_m)) {
      fix.covariance_m2 = *cov;
      return;
    }
    fix.message += "; ceres::Covariance failed, analytic covariance reported";
  }
  fix.covariance_m2 = sigma2 * dop.g;
}

// Converged first, then the lower cost; the earlier on a tie (deterministic).
bool better(const mlat::Refined& a, const mlat::Refined& b) {
  if (a.converged != b.converged) return a.converged;
  return a.sum_sq_m2 < b.sum_sq_m2;
}

// The lowest-cost converged candidate (any when none converged).
const mlat::Refined& best_of(const mlat::Candidates& candidates) {
  const mlat::Refined* best = &candidates.solutions.front();
  for (const auto& s : candidates.solutions)
    if (better(s, *best)) best = &s;
  return *best;
}

// Full-rank geometry whose fit is not proven global: the leave-one-out and
// reflection starts, then grid starts over what could still cost less; every
// solution becomes a candidate (so a second minimum that fits equally is seen).
void search_globally(const mlat::CentredProblem& problem, const mlat::BeaconGeometry& geometry,
                     bool weak, const OracleOptions& options, mlat::RangeSolver& solver,
                     mlat::Candidates& candidates) {
  std::vector<Vec3> starts = mlat::leave_one_out_starts(problem, options);
  if (!weak) {
    // The reflection starts weak geometry has already had.
    const std::vector<Vec3> reflections = mlat::closed_form_starts(problem, geometry, true);
    starts.insert(starts.end(), reflections.begin() + 1, reflections.end());
  }
  for (const Vec3& start : starts) candidates.solutions.push_back(solver.solve(start));
  // Grid rounds: a lower cost found shrinks the region, so grid it again.
  for (int round = 0; round < kGridRounds; ++round) {
    const mlat::Refined& best = best_of(candidates);
    const double cost_m2 = best.sum_sq_m2;
    // (Only a converged solution is a minimum the proof can be about.)
    if (best.converged && mlat::proven_global(problem, geometry, cost_m2)) return;
    std::vector<Vec3> known_c_m;
    for (const auto& s : candidates.solutions) known_c_m.push_back(s.pos_c_m);
    const std::vector<Vec3> grid =
        mlat::grid_starts(problem, geometry, cost_m2, known_c_m, kGridStarts);
    for (const Vec3& start : grid) candidates.solutions.push_back(solver.solve(start));
    if (!(best_of(candidates).sum_sq_m2 < cost_m2)) return;
  }
}

// The same for mirror-symmetric geometry, where each solution stands for a
// pair: the lowest-cost solution on the +normal side of all starts, from
// `first` on. Each start is solved by the symmetric solver and by the plain
// one (reflected to that side): in a thin plane the symmetric solver's
// in-span problem can wander off where the plain one does not.
mlat::Refined global_symmetric(const mlat::CentredProblem& problem,
                               const mlat::BeaconGeometry& geometry, const OracleOptions& options,
                               const Vec3& first_start_c_m, mlat::RangeSolver& solver,
                               mlat::LocalSolver local, mlat::Refined first,
                               int& extra_iterations) {
  const Eigen::Vector3d normal = geometry.weakest_direction();
  mlat::Refined best = std::move(first);
  std::vector<Vec3> known_c_m{best.pos_c_m};
  const auto keep = [&](mlat::Refined s) {
    extra_iterations += s.iterations;
    known_c_m.push_back(s.pos_c_m);
    if (better(s, best)) best = std::move(s);
  };
  const auto solve_plain = [&](const Vec3& start) {
    mlat::Refined s = solver.solve(start);
    if (normal.dot(s.pos_c_m) < 0.0) {
      // (The layout is symmetric only up to rounding: the cost is the mirror's own.)
      s.pos_c_m = mlat::mirror_about(s.pos_c_m, normal);
      s.sum_sq_m2 = mlat::sum_sq_residuals_m2(problem, s.pos_c_m);
    }
    keep(std::move(s));
  };
  const auto solve_from = [&](const Vec3& start) {
    keep(mlat::solve_mirror_symmetric(problem, geometry, start, options, local));
    solve_plain(start);
  };
  solve_plain(first_start_c_m);
  // (The other mirror start is the same start to the symmetric solver.)
  for (const Vec3& start : mlat::leave_one_out_starts(problem, options)) solve_from(start);
  for (int round = 0; round < kGridRounds; ++round) {
    const double cost_m2 = best.sum_sq_m2;
    if (best.converged && mlat::proven_global(problem, geometry, cost_m2)) break;
    for (const Vec3& start : mlat::grid_starts(problem, geometry, cost_m2, known_c_m, kGridStarts))
      solve_from(start);
    if (!(best.sum_sq_m2 < cost_m2)) break;
  }
  return best;
}

}  // namespace

OracleFix mlat::solve_static_fix(const LblConfig& config, const Ping& ping,
                                 const OracleOptions& options, mlat::LocalSolver local) {
  OracleFix fix;
  mlat::CentredProblem problem;
  if (auto why = mlat::prepare_problem(config, ping, options, problem)) {
    fix.termination = OracleTermination::kInvalidInput;
    fix.message = "invalid input: " + *why;
    return fix;
  }
  const int dims = problem.dims;
  const int n = static_cast<int>(problem.beacons_c_m.size());
  fix.replies_used = n;
  fix.solved_dims = dims;
  fix.range_sigma_m = problem.range_sigma_m;
  fix.beacons_used = problem.beacon_index;
  if (n < dims) {
    return too_few(std::move(fix),
                   "replies: " + std::to_string(n) + ", at least " + std::to_string(dims) +
                       (dims == 2 ? " needed at known depth" : " needed without depth"));
  }
  const mlat::BeaconGeometry geometry =
      mlat::analyse_geometry(problem, options.degenerate_tolerance);
  if (geometry.rank < dims - 1) {
    return too_few(std::move(fix), dims == 2 ? "replying beacons coincide horizontally: a circle "
                                               "of solutions at this depth"
                                             : "replying beacons collinear or coincident: a circle "
                                               "of solutions");
  }

  mlat::RangeSolver solver(problem, options, local);
  mlat::Candidates candidates;
  const bool deficient = geometry.rank == dims - 1;
  // Weak full-rank geometry is also solved from the mirror starts so that a
  // local minimum on the wrong side is never taken silently.
  const bool weak = !deficient && geometry.spread_ratio < options.weak_geometry_ratio;
  const std::vector<Vec3> starts = mlat::closed_form_starts(problem, geometry, weak);
  int extra_iterations = 0;  // of starts whose solutions are not candidates
  // The proof for the last cost asked about (one solution is asked twice).
  double proof_cost_m2 = std::numeric_limits<double>::quiet_NaN();
  bool proof = false;
  const auto proven = [&](double cost_m2) {
    if (!(cost_m2 == proof_cost_m2)) {
      proof_cost_m2 = cost_m2;
      proof = mlat::proven_global(problem, geometry, cost_m2);
    }
    return proof;
  };
  if (deficient) {
    // Exact mirror symmetry: solve once, reflect for the other solution.
    mlat::Refined plus =
        mlat::solve_mirror_symmetric(problem, geometry, starts.front(), options, local);
    if (!(plus.converged && mlat::proven_global(problem, geometry, plus.sum_sq_m2))) {
      plus = global_symmetric(problem, geometry, options, starts.front(), solver, local, plus,
                              extra_iterations);
    }
    mlat::Refined minus = plus;
    minus.pos_c_m = mlat::mirror_about(plus.pos_c_m, geometry.weakest_direction());
    minus.sum_sq_m2 = 0.0;
    for (double r : mlat::range_residuals_m(problem, minus.pos_c_m)) minus.sum_sq_m2 += r * r;
    minus.iterations = 0;
    candidates.solutions = {plus, minus};
  } else {
    candidates.solutions.push_back(solver.solve(starts.front()));
    // Weak geometry's mirror and reflection starts look for a second
    // minimum that fits about as well as the first (AMBIGUOUS). There is
    // none where the first is proven global even for the cost
    // ambiguity_chi2 above its own: everything costing that much lies where
    // the cost has one minimum (and so does everything costing no more than
    // the first: it is proven global too). The fast path's starts each end
    // at a minimum, so they could find no other; the reference path, whose
    // starts can stop short, solves them all.
    const mlat::Refined& first = candidates.solutions.front();
    const double band_m2 = options.ambiguity_chi2 * problem.range_sigma_m * problem.range_sigma_m;
    const bool alone = local == mlat::LocalSolver::kTinySolver && starts.size() > 1 &&
                       first.converged &&
                       mlat::proven_global(problem, geometry, first.sum_sq_m2 + band_m2);
    if (alone) {
      proof_cost_m2 = first.sum_sq_m2;
      proof = true;
    } else {
      for (size_t i = 1; i < starts.size(); ++i)
        candidates.solutions.push_back(solver.solve(starts[i]));
    }
  }
  std::optional<Vec3> prior_c_m;
  if (ping.prior_pos_end_m) prior_c_m = *ping.prior_pos_end_m - problem.origin_end_m;
  mlat::Selection selection =
      mlat::select_solution(problem, geometry, candidates, prior_c_m, options);
  mlat::Dop dop =
      mlat::dilution_of_precision(problem, candidates.solutions[selection.primary].pos_c_m);
  if (!deficient && !weak && (dop.singular || dop.hdop > options.hdop_threshold)) {
    // Far outside the array the geometry is weak although the beacons are
    // not: try the mirror of the fix too.
    const Vec3 mirror = mlat::mirror_about(candidates.solutions[selection.primary].pos_c_m,
                                           geometry.weakest_direction());
    candidates.solutions.push_back(solver.solve(mirror));
    selection = mlat::select_solution(problem, geometry, candidates, prior_c_m, options);
    dop = mlat::dilution_of_precision(problem, candidates.solutions[selection.primary].pos_c_m);
  }
  if (!deficient) {
    const mlat::Refined& found = candidates.solutions[selection.primary];
    if (!(found.converged && proven(found.sum_sq_m2))) {
      search_globally(problem, geometry, weak, options, solver, candidates);
      selection = mlat::select_solution(problem, geometry, candidates, prior_c_m, options);
      dop = mlat::dilution_of_precision(problem, candidates.solutions[selection.primary].pos_c_m);
    }
  }

  const mlat::Refined& best = candidates.solutions[selection.primary];
  fix.pos_end_m = best.pos_c_m + problem.origin_end_m;
  if (selection.mirror)
    fix.mirror_pos_end_m = candidates.solutions[*selection.mirror].pos_c_m + problem.origin_end_m;
  fix.residuals_m = mlat::range_residuals_m(problem, best.pos_c_m);
  const double sigma2 = problem.range_sigma_m * problem.range_sigma_m;
  fix.cost_m2 = best.sum_sq_m2;
  fix.chi2 = best.sum_sq_m2 / sigma2;
  fix.dof = n - dims;
  fix.iterations = extra_iterations;
  for (const auto& s : candidates.solutions) fix.iterations += s.iterations;
  fix.hdop = dop.hdop;
  fix.vdop = dop.vdop;
  fix.gdop = dop.gdop;
  fix.crb_horizontal_m = problem.range_sigma_m * dop.hdop;
  fix.crb_position_m = problem.range_sigma_m * dop.gdop;
  fix.geometry = mlat::classify(geometry, dims, selection, dop, options);

  if (best.converged) {
    fix.termination = OracleTermination::kConverged;
    fix.usable = true;
    fix.message =
        std::string("converged: ") + to_string(fix.geometry) + ", " + format_dop("HDOP", dop.hdop);
  } else {
    fix.termination = OracleTermination::kNoConvergence;
    fix.message = "no convergence: " + best.message;
  }
  if (!selection.why.empty()) fix.message += "; " + selection.why;
  fill_covariance(fix, dop, solver, problem, best.pos_c_m, options);
  return fix;
}

}  // namespace lblcheck
