// The two residuals the oracle minimises, each for one reply, as plain
// functions of the parameters (internal). Both local solvers evaluate them:
// the ceres::Problem's cost functions (multilateration_ceres.cpp,
// multilateration_mirror.cpp) and ceres::TinySolver's functors
// (multilateration_tiny.cpp), so the two minimise the same numbers.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "core/geometry.h"

namespace lblcheck::mlat {

// |p - beacon| - range; D = 2 solves (x, y) at the known depth.
template <int D>
struct RangeResidual {
  Vec3 beacon_c_m = Vec3::Zero();
  double range_m = 0.0;
  double depth_c_m = 0.0;  // the solve depth (D == 2)

  // gradient (D values) may be null. False when the residual is not finite.
  bool evaluate(const double* p, double* residual, double* gradient) const {
    double d[3] = {p[0] - beacon_c_m.x(), p[1] - beacon_c_m.y(), 0.0};
    if constexpr (D == 3) {
      d[2] = p[2] - beacon_c_m.z();
    } else {
      d[2] = depth_c_m - beacon_c_m.z();
    }
    const double dist_m = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    *residual = dist_m - range_m;
    if (gradient != nullptr) {
      // At the beacon itself the range has no gradient (a cone tip); zero is
      // the subgradient that lets the other replies decide.
      for (int k = 0; k < D; ++k) gradient[k] = dist_m > 0.0 ? d[k] / dist_m : 0.0;
    }
    return std::isfinite(*residual);
  }
};

// The mirror-symmetric residual: D parameters, D - 1 in-span coordinates a,
// then u (the squared offset from the beacons' line/plane).
template <int D>
struct SymmetricRangeResidual {
  Eigen::Matrix<double, D - 1, 1> beacon_a = Eigen::Matrix<double, D - 1, 1>::Zero();
  // The squared distance that does not depend on the solution (the beacon's
  // own tiny offset from the plane, and the vertical offset to the known
  // depth in 2-D).
  double fixed_sq_m2 = 0.0;
  double range_m = 0.0;

  // False (an imaginary distance: the step is rejected) when u reaches
  // below the plane's own offset, or the residual is not finite.
  bool evaluate(const double* p, double* residual, double* gradient) const {
    double sq = fixed_sq_m2 + p[D - 1];
    for (int k = 0; k < D - 1; ++k) sq += (p[k] - beacon_a[k]) * (p[k] - beacon_a[k]);
    if (sq < 0.0) return false;
    const double dist_m = std::sqrt(sq);
    *residual = dist_m - range_m;
    if (gradient != nullptr) {
      for (int k = 0; k < D - 1; ++k)
        gradient[k] = dist_m > 0.0 ? (p[k] - beacon_a[k]) / dist_m : 0.0;
      gradient[D - 1] = dist_m > 0.0 ? 0.5 / dist_m : 0.0;
    }
    return std::isfinite(*residual);
  }
};

}  // namespace lblcheck::mlat
