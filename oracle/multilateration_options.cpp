// Names of the oracle's enums (as printed by `lblcheck fix`) and validation
// of OracleOptions.
#include <cmath>

#include "oracle/internal/lazy_message.h"
#include "oracle/multilateration.h"

namespace lblcheck {

const char* to_string(GeometryClass c) {
  switch (c) {
    case GeometryClass::kWellPosed:
      return "WELL_POSED";
    case GeometryClass::kIllConditioned:
      return "ILL_CONDITIONED";
    case GeometryClass::kAmbiguous:
      return "AMBIGUOUS";
    case GeometryClass::kInsufficient:
      return "INSUFFICIENT";
  }
  return "UNKNOWN";
}

const char* to_string(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone:
      return "none";
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  return "unknown";
}

const char* to_string(CovarianceSource source) {
  switch (source) {
    case CovarianceSource::kCeres:
      return "ceres";
    case CovarianceSource::kAnalytic:
      return "analytic";
  }
  return "unknown";
}

const char* to_string(OracleTermination t) {
  switch (t) {
    case OracleTermination::kConverged:
      return "CONVERGED";
    case OracleTermination::kNoConvergence:
      return "NO_CONVERGENCE";
    case OracleTermination::kInvalidInput:
      return "INVALID_INPUT";
    case OracleTermination::kTooFewReplies:
      return "TOO_FEW_REPLIES";
  }
  return "UNKNOWN";
}

std::string OracleOptions::validate() const {
  mlat::LazyMessage why;
  const auto positive = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0))
      why << name << " must be finite and > 0 (got " << v << "); ";
  };
  positive(timing_sigma_s, "timing_sigma_s");
  positive(loss_scale_m, "loss_scale_m");
  positive(ambiguity_chi2, "ambiguity_chi2");
  if (!(hdop_threshold > 0.0) || std::isnan(hdop_threshold))
    why << "hdop_threshold must be > 0 (got " << hdop_threshold << "); ";
  if (max_iterations < 1) why << "max_iterations must be >= 1 (got " << max_iterations << "); ";
  if (!(degenerate_tolerance > 0.0 && degenerate_tolerance < 1.0))
    why << "degenerate_tolerance must be in (0, 1) (got " << degenerate_tolerance << "); ";
  if (!(weak_geometry_ratio >= 0.0 && weak_geometry_ratio <= 1.0))
    why << "weak_geometry_ratio must be in [0, 1] (got " << weak_geometry_ratio << "); ";
  if (loss != RobustLoss::kNone && loss != RobustLoss::kHuber && loss != RobustLoss::kCauchy)
    why << "loss is not a RobustLoss; ";
  if (covariance != CovarianceSource::kCeres && covariance != CovarianceSource::kAnalytic)
    why << "covariance is not a CovarianceSource; ";
  std::string out = why.str();
  if (out.size() >= 2) out.resize(out.size() - 2);  // drop the trailing "; "
  return out;
}

}  // namespace lblcheck
