// Internal pieces of the multilateration oracle (oracle/multilateration.h),
// one file each: input reduction, geometry rank and closed-form start, the
// Ceres refinement, DOP/covariance diagnostics, solution selection.
// Everything here works in a frame centred on the replying beacons so that
// UTM-sized coordinates (500 km) do not cost precision.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "oracle/multilateration.h"

namespace lblcheck::mlat {

// The ping reduced to what the solver needs. Positions are END metres minus
// origin_end_m. For dims == 2 every solution has z = depth_c_m.
struct CentredProblem {
  int dims = 3;
  Vec3 origin_end_m = Vec3::Zero();  // centroid of the replying beacons
  std::vector<Vec3> beacons_c_m;     // replying beacons, centred
  std::vector<double> ranges_m;      // one-way range to each
  std::vector<int> beacon_index;     // config index of each
  double depth_c_m = 0.0;            // known depth minus origin z (dims == 2)
  double range_sigma_m = 0.0;
  double scale_m = 1.0;  // beacon spread + largest range: a length for tolerances
};

// Validates the ping and reduces it. Returns a message when the input is
// invalid (termination kInvalidInput), std::nullopt when `out` is filled.
std::optional<std::string> prepare_problem(const LblConfig& config, const Ping& ping,
                                           const OracleOptions& options, CentredProblem& out);

// Spread of the replying beacons in the solved coordinates (horizontal for
// dims == 2). Directions are unit vectors in the centred frame (z = 0 in 2-D).
struct BeaconGeometry {
  int dims = 3;
  int rank = 0;  // affine rank: number of non-degenerate directions
  Eigen::Matrix3d directions = Eigen::Matrix3d::Zero();  // columns, largest spread first
  Eigen::Vector3d spread_m2 = Eigen::Vector3d::Zero();   // eigenvalues of sum q q^T
  double spread_ratio = 0.0;                  // sqrt(smallest / largest) over the solved dims
  Eigen::Vector3d weakest_direction() const;  // normal of the best-fit line/plane
};
BeaconGeometry analyse_geometry(const CentredProblem& problem, double degenerate_tolerance);

// Closed-form starts: the range equations minus their mean are linear in the
// position; the degenerate direction (when rank == dims - 1) comes from the
// mean equation as +-t, giving the two mirror starts. Full rank gives one
// start, plus, if multi_start, the two +-t starts along the weakest direction
// and the reflections of the linear start across the parallel (line or plane)
// through each beacon.
std::vector<Vec3> closed_form_starts(const CentredProblem& problem, const BeaconGeometry& geometry,
                                     bool multi_start);

// Reflection of a centred position across the beacons' best-fit line/plane
// (through the centred origin) with unit normal `normal`.
Vec3 mirror_about(const Vec3& pos_c_m, const Eigen::Vector3d& normal);

struct Refined {
  Vec3 pos_c_m = Vec3::Zero();
  bool converged = false;
  std::string message;     // Ceres' message when not converged
  double sum_sq_m2 = 0.0;  // plain (not robustified) sum of squared range residuals
  int iterations = 0;
};

// Which Ceres solver refines each start. kTinySolver: ceres::TinySolver on
// the plain cost (a robust loss falls back to kCeresProblem), and
// ceres::Covariance's DENSE_SVD computation done on the Jacobian directly;
// kCeresProblem: a ceres::Problem, ceres::Solve and ceres::Covariance, the
// reference the fast path is tested against (same minima, same covariance
// to the rounding).
enum class LocalSolver { kTinySolver, kCeresProblem };

// Ceres refinement; one object solves any number of starts of one problem and
// then gives the ceres::Covariance at a chosen solution.
class RangeSolver {
 public:
  RangeSolver(const CentredProblem& problem, const OracleOptions& options,
              LocalSolver local = LocalSolver::kTinySolver);
  ~RangeSolver();
  RangeSolver(const RangeSolver&) = delete;
  RangeSolver& operator=(const RangeSolver&) = delete;

  Refined solve(const Vec3& start_c_m);
  // sigma_r^2-scaled covariance of the solved coordinates at pos_c_m (3x3, z
  // zero in 2-D) as ceres::Covariance gives it (with the robust loss'
  // reweighting), or std::nullopt when rank deficient.
  std::optional<Eigen::Matrix3d> covariance_m2(const Vec3& pos_c_m);

 private:
  struct Impl;
  Impl* impl_;
};

// Degenerate geometry (rank == dims - 1): solves the mirror-symmetric problem
// in (in-span coordinates, squared offset from the beacons' line/plane) and
// returns the solution on the +normal side; its mirror is mirror_about(it).
Refined solve_mirror_symmetric(const CentredProblem& problem, const BeaconGeometry& geometry,
                               const Vec3& start_c_m, const OracleOptions& options,
                               LocalSolver local = LocalSolver::kTinySolver);

// The global search (multilateration_global.cpp). proven_global: whether a
// local minimum of this cost is certainly the global one (every point
// costing no more lies in a ball over which the cost is strictly convex), or
// the cost is below cost_bound_m2 (an exact fit). Otherwise the starts below
// are solved too: the closed-form solutions of each leave-one-out subset, and
// up to max_starts discrete local minima of the cost on a grid over the
// region where points cost no more than cost_m2, away from known_c_m.
double cost_bound_m2(const CentredProblem& problem);
bool proven_global(const CentredProblem& problem, const BeaconGeometry& geometry, double cost_m2);
std::vector<Vec3> leave_one_out_starts(const CentredProblem& problem, const OracleOptions& options);
std::vector<Vec3> grid_starts(const CentredProblem& problem, const BeaconGeometry& geometry,
                              double cost_m2, const std::vector<Vec3>& known_c_m, int max_starts);

// Newton's method with the exact Hessian from pos_c_m (for a start Ceres
// leaves still descending); true when it converged to a minimum.
bool newton_polish(const CentredProblem& problem, Vec3& pos_c_m);

// Range residuals |pos - beacon| - range at a centred position.
std::vector<double> range_residuals_m(const CentredProblem& problem, const Vec3& pos_c_m);
// Their sum of squares (the least-squares cost), without allocating.
double sum_sq_residuals_m2(const CentredProblem& problem, const Vec3& pos_c_m);

// Analytic diagnostics at a centred position from the unit line-of-sight Jacobian.
// When H^T H is singular at the point (e.g. on the beacon plane in 3-D) the
// unobservable coordinates get infinite variance and the rest the
// pseudo-inverse, so the paper's mid-water case still has a finite HDOP.
struct Dop {
  bool singular = false;  // H^T H not invertible at this point
  double hdop = 0.0, vdop = 0.0, gdop = 0.0;
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();  // (H^T H)^-1 (pseudo-inverse + inf) in 3x3
};
Dop dilution_of_precision(const CentredProblem& problem, const Vec3& pos_c_m);

// sigma_r^2 (J^T J)^-1 of the plain cost at pos_c_m (3x3, z zero in 2-D)
// computed as ceres::Covariance's DENSE_SVD does (J = U S V^T, V S^-2 V^T),
// or std::nullopt where it would report rank deficiency.
std::optional<Eigen::Matrix3d> jacobian_covariance_m2(const CentredProblem& problem,
                                                      const Vec3& pos_c_m);

// The result of all starts, before it becomes an OracleFix.
struct Candidates {
  std::vector<Refined> solutions;  // one per start
};

// Which solution is the fix and which (if any) is its mirror.
struct Selection {
  int primary = 0;
  std::optional<int> mirror;
  bool ambiguous = false;
  std::string why;  // for the message
};
// geometry-deficient (rank == dims - 1) problems are always ambiguous; with a
// prior the primary is the solution nearer to it, else the lower cost, with a
// deterministic orientation rule for exact ties.
Selection select_solution(const CentredProblem& problem, const BeaconGeometry& geometry,
                          const Candidates& candidates, const std::optional<Vec3>& prior_c_m,
                          const OracleOptions& options);

// Final class from geometry, selection and DOP.
GeometryClass classify(const BeaconGeometry& geometry, int dims, const Selection& selection,
                       const Dop& dop, const OracleOptions& options);

// solve_fix for a ping without motion (ping.motion ignored): the whole
// solve. solve_fix (multilateration_motion.cpp) wraps it for a moving vehicle.
OracleFix solve_static_fix(const LblConfig& config, const Ping& ping, const OracleOptions& options,
                           LocalSolver local = LocalSolver::kTinySolver);

// The static ping whose ranges a moving vehicle's replies give at the
// reference point ref_end_m: each reply's round trip less what the motion
// added to it there (ping.motion set; the turnaround and sound speed of
// config), the depth and prior moved to the transducer. At the reference
// point the static range residuals of this ping at the transducer are the
// moving model's residuals, c/2 times the round-trip time error.
Ping static_equivalent_ping(const LblConfig& config, const Ping& ping, const Vec3& ref_end_m);

}  // namespace lblcheck::mlat
