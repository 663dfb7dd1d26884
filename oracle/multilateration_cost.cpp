// The oracle's least-squares cost at any position, for judging estimators by
// cost rather than by distance from the truth. Shares the oracle's input
// reduction so that ranges, depth handling and centring are the same.
#include <limits>

#include "oracle/internal/multilateration_detail.h"

namespace lblcheck {

double least_squares_cost_m2(const LblConfig& config, const Ping& ping, const Vec3& pos_end_m) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  if (ping.motion && !ping.motion->is_static()) {
    // The moving model's residuals: the static ones of the transducer with
    // the motion's share at pos_end_m taken off (multilateration_motion.cpp).
    if (!pos_end_m.allFinite()) return kNan;
    return least_squares_cost_m2(config, mlat::static_equivalent_ping(config, ping, pos_end_m),
                                 transducer_pos_end_m(pos_end_m, *ping.motion));
  }
  mlat::CentredProblem problem;
  if (mlat::prepare_problem(config, ping, OracleOptions{}, problem) || !pos_end_m.allFinite())
    return kNan;
  Vec3 pos_c_m = pos_end_m - problem.origin_end_m;
  if (problem.dims == 2) pos_c_m.z() = problem.depth_c_m;  // the ping's depth, as the oracle
  return mlat::sum_sq_residuals_m2(problem, pos_c_m);
}

}  // namespace lblcheck
