// The benchmark multilateration solver (Ceres nonlinear least squares on
// ranges) against which every estimator under test is judged, with geometry
// diagnostics that say when the geometry itself is the problem.
//
// Conventions:
// - Ranges come from round-trip times: range_m = (twtt_s - turnaround_s) / 2 * c.
// - timing_sigma_s is the noise of the ONE-WAY travel time, so the range sigma is
//   c * timing_sigma_s (a round-trip time then has sigma 2 * timing_sigma_s).
// - With a depth reading the solve is 2-D (x, y at that depth; the depth sensor
//   is taken as exact, so covariance rows/columns for z are zero). Without one
//   it is 3-D. When every replying beacon lies in one plane (the paper's square:
//   all beacons at 10 m) a 3-D solve is always mirror-ambiguous about that
//   plane: the class is AMBIGUOUS and both solutions are reported.
// - Geometry classes: rank of the replying beacons in the solved coordinates
//   (2-D: horizontal positions; 3-D: positions). Full rank: WELL_POSED, or
//   ILL_CONDITIONED when HDOP > hdop_threshold. One direction short (two
//   beacons or collinear at known depth, coplanar without depth): AMBIGUOUS,
//   mirror solutions about the beacons' line/plane. Two or more short: a
//   circle of solutions, INSUFFICIENT. Weak but full-rank geometry is always
//   solved from the mirror and reflection starts too; if two distinct minima
//   found by any of the starts both fit (within ambiguity_chi2) the fix is
//   AMBIGUOUS too.
// - The fix is the GLOBAL minimum of the least-squares cost (sum over the
//   replying beacons of (|p - b| - r)^2; least_squares_cost_m2 below), not just
//   the minimum nearest the closed-form start. The local solution is first
//   tried for a proof: every point costing no more than it lies within a ball
//   about the closed-form solution (the differenced range equations are
//   exactly linear in p), and where a lower bound of the cost's Hessian is
//   positive definite over that ball (or over sub-cubes of it; for mirror
//   layouts in the symmetric solver's coordinates) the minimum is unique, so
//   it is the one found. A fit within 1e-24 scale^2 of zero is taken as
//   proven. Otherwise (a late reply, thin or near-collinear geometry) the
//   oracle also solves from the closed-form solution of every leave-one-out
//   subset of the replies, the reflections across the beacons' principal
//   line/plane and each beacon's parallel, and the discrete local minima of
//   the cost on a grid over the region that could still cost less, and keeps
//   the lowest cost (tested against a dense brute-force search on
//   hundreds of random layouts). Each start is refined by Levenberg-Marquardt
//   (ceres::TinySolver) and finished by Newton's method with the exact
//   Hessian, so the fix is the minimum itself to the rounding of the cost
//   (ceres::Solve stops within its tolerance of it: microns with a late
//   reply); mirror-symmetric layouts are solved in the symmetric solver's
//   coordinates to a tight tolerance. A start that runs out of iterations
//   is resumed. With a robust loss ceres::Solve refines the same starts and
//   the proof is still made on the plain cost, so it is a guarantee for
//   RobustLoss::kNone only.
// - The CRB is sigma_r^2 (H^T H)^-1 with H the unit line-of-sight Jacobian,
//   evaluated at the fix (the oracle does not know the truth); GDOP is the DOP
//   of all solved coordinates (no clock term: round-trip ranging).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/ping.h"

namespace lblcheck {

enum class GeometryClass {
  kWellPosed,       // a unique, well-conditioned fix
  kIllConditioned,  // unique but HDOP over the threshold
  kAmbiguous,       // two solutions fit equally (mirror): both reported
  kInsufficient,    // too few replies to fix at all
};
const char* to_string(GeometryClass c);  // "WELL_POSED", "ILL_CONDITIONED", ...

enum class RobustLoss { kNone, kHuber, kCauchy };
const char* to_string(RobustLoss loss);  // "none", "huber", "cauchy"

// Where OracleFix::covariance_m2 comes from. kCeres is ceres::Covariance's
// (DENSE_SVD: the SVD of the Jacobian at the fix; computed directly for the
// plain cost, by ceres::Covariance itself with a robust loss, whose
// reweighting it includes); kAnalytic is sigma_r^2 (J^T J)^-1 from the
// eigen-decomposition of the unweighted J^T J (about 0.7 us cheaper).
enum class CovarianceSource { kCeres, kAnalytic };
const char* to_string(CovarianceSource source);

struct OracleOptions {
  double timing_sigma_s = 1e-5;  // one-way timing noise for covariance / CRB (range sigma = c * it)
  double hdop_threshold = 10.0;  // above: ILL_CONDITIONED
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale_m = 1.0;  // residual size where the robust loss starts to bend
  int max_iterations = 50;
  CovarianceSource covariance = CovarianceSource::kCeres;
  // Beacon spread (smallest / largest singular value of the centred beacon
  // positions) below which a direction counts as degenerate (collinear/coplanar).
  double degenerate_tolerance = 1e-9;
  // Spread ratio below which full-rank geometry is also solved from the mirror start.
  double weak_geometry_ratio = 0.2;
  // A second, distinct minimum whose chi-square exceeds the best by at most this
  // much "fits equally": the fix is AMBIGUOUS (9 = 3 sigma for one degree of freedom).
  double ambiguity_chi2 = 9.0;
  // Returns an empty string when valid, otherwise what is wrong.
  std::string validate() const;
};

enum class OracleTermination { kConverged, kNoConvergence, kInvalidInput, kTooFewReplies };
const char* to_string(OracleTermination t);  // "CONVERGED", "NO_CONVERGENCE", ...

struct OracleFix {
  OracleTermination termination = OracleTermination::kInvalidInput;
  std::string message;
  bool usable = false;  // pos_end_m is a fix (for AMBIGUOUS: one of the two, see mirror)
  GeometryClass geometry = GeometryClass::kInsufficient;
  Vec3 pos_end_m = Vec3::Zero();
  std::optional<Vec3> mirror_pos_end_m;  // the other solution when AMBIGUOUS
  std::vector<double> residuals_m;       // per beacon used: |pos - beacon| - range
  std::vector<int> beacons_used;         // config index of each residual
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();  // END frame; z zero in 2-D
  double hdop = 0.0, vdop = 0.0, gdop = 0.0;  // infinite when the geometry is singular at the fix
  double crb_horizontal_m = 0.0;              // sqrt of the Cramer-Rao bound on horizontal error
  double crb_position_m = 0.0;  // sqrt of the Cramer-Rao bound on the solved coordinates
  double range_sigma_m = 0.0;   // c * timing_sigma_s, the sigma behind covariance and CRB
  double cost_m2 = 0.0;         // sum of squared residuals (plain, even with a robust loss)
  double chi2 = 0.0;            // cost_m2 / range_sigma^2
  int dof = 0;                  // replies_used - solved coordinates
  int replies_used = 0;
  int solved_dims = 0;  // 2 (depth given) or 3
  int iterations = 0;   // Ceres iterations over all starts
};

// Solves one ping. Never throws for bad pings: they are statuses in the result.
// Deterministic: same inputs give bit-identical outputs.
OracleFix solve_fix(const LblConfig& config, const Ping& ping, const OracleOptions& options = {});

// The least-squares cost the oracle minimises, at any position: the sum over
// the replying beacons of (|pos - beacon| - range)^2 in m^2, with the oracle's
// ranges (range_from_twtt_m: turnaround removed, config sound speed). When the
// ping has a depth the oracle solves in 2-D at that depth, so the cost is
// evaluated at (pos.x, pos.y, ping depth): the z of pos_end_m is ignored.
// Computed about the replying beacons' centroid, like the oracle, so that
// UTM-sized coordinates keep their precision. NaN when the ping or config is
// invalid (what solve_fix reports as kInvalidInput) or pos_end_m is not
// finite; 0 when no beacon replied. Use it to judge an estimator's fix as "no
// costlier than the oracle's fix" (compare with OracleFix::cost_m2).
double least_squares_cost_m2(const LblConfig& config, const Ping& ping, const Vec3& pos_end_m);

}  // namespace lblcheck
