// Closed-form starting point for the range solve: subtracting the mean of
// the squared-range equations |q - b_i|^2 = r_i^2 cancels |q|^2 and leaves a
// linear least-squares problem (exact for exact ranges). It also exposes the
// geometry that has no unique answer: collinear beacons, and coplanar beacons
// without a depth (two mirror roots).
#pragma once

#include "estimators/internal/centred_problem.h"

namespace lblcheck::estimators {

enum class StartKind {
  kUnique,     // pos_local_m is the start
  kTwoRoots,   // 3-D, coplanar beacons: pos_local_m and mirror_local_m mirror each other
  kCollinear,  // the replying beacons lie on a line (horizontally, when the depth is known)
};

struct LinearStart {
  StartKind kind = StartKind::kCollinear;
  Vec3 pos_local_m = Vec3::Zero();
  Vec3 mirror_local_m = Vec3::Zero();
  double spread_m = 0.0;  // RMS distance of the beacons from their best line (or plane)
};

// Beacons whose RMS distance from their best-fit line is under this fraction of
// their extent along it (or under 1 mm) count as collinear; the same test
// against the best-fit plane decides coplanarity in 3-D.
inline constexpr double kFlatnessRatio = 1e-6;
inline constexpr double kFlatnessFloorM = 1e-3;

// Depth known: solves for (x, y) at z = z_local_m. Needs count >= 3.
LinearStart linearised_start_2d(const CentredProblem& problem);
// Depth unknown: non-coplanar beacons (count >= 4) give a unique start;
// coplanar ones (always so for 3) give the two mirror roots.
LinearStart linearised_start_3d(const CentredProblem& problem);

}  // namespace lblcheck::estimators
