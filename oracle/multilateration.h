// The benchmark multilateration solver (Ceres nonlinear least squares on
// ranges) against which every estimator under test is judged, with geometry
// diagnostics that say when the geometry itself is the problem.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/ping.h"

namespace lblcheck {

enum class GeometryClass {
  kWellPosed,        // a unique, well-conditioned fix
  kIllConditioned,   // unique but HDOP over the threshold
  kAmbiguous,        // two solutions fit equally (mirror): both reported
  kInsufficient,     // too few replies to fix at all
};
const char* to_string(GeometryClass c);

enum class RobustLoss { kNone, kHuber, kCauchy };

struct OracleOptions {
  double timing_sigma_s = 1e-5;      // one-way timing noise for covariance / CRB
  double hdop_threshold = 10.0;      // above: ILL_CONDITIONED
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale_m = 1.0;
  int max_iterations = 50;
  // Returns an empty string when valid, otherwise what is wrong.
  std::string validate() const;
};

enum class OracleTermination { kConverged, kNoConvergence, kInvalidInput, kTooFewReplies };
const char* to_string(OracleTermination t);

struct OracleFix {
  OracleTermination termination = OracleTermination::kInvalidInput;
  std::string message;
  bool usable = false;  // pos_end_m is a fix
  GeometryClass geometry = GeometryClass::kInsufficient;
  Vec3 pos_end_m = Vec3::Zero();
  std::optional<Vec3> mirror_pos_end_m;  // the other solution when AMBIGUOUS
  std::vector<double> residuals_m;       // per beacon used (range residuals)
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();
  double hdop = 0.0, gdop = 0.0;
  double crb_horizontal_m = 0.0;  // sqrt of the Cramer-Rao bound on horizontal error
  int replies_used = 0;
};

// Solves one ping. Never throws for bad pings: they are statuses in the result.
OracleFix solve_fix(const LblConfig& config, const Ping& ping, const OracleOptions& options = {});

}  // namespace lblcheck
