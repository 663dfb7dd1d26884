// Which of the refined solutions is the fix, whether a second one fits as
// well (AMBIGUOUS), and the geometry class. Kept apart from the solver so the
// rules can be read, and tested, in one place.
#include <cmath>
#include <limits>

#include "oracle/internal/multilateration_detail.h"

namespace lblcheck::mlat {
namespace {

// A deterministic side for exact mirror ties without a prior. In 3-D the
// mirror is about the beacon plane: a solution above the sea surface (z < 0)
// is impossible, and LBL beacons usually sit below the vehicle (on the
// seabed), so the shallower in-water solution comes first. In 2-D (mirror
// about the beacons' line), and in 3-D where the plane is vertical (both
// solutions at one depth), the side with the normal's first component
// that is not zero positive comes first; "zero" and "one depth" up to the
// rounding of the normal and the solve, so that which comes first never
// depends on how the solver rounded.
bool comes_first(const Vec3& a_c_m, const Vec3& b_c_m, const CentredProblem& problem,
                 const Eigen::Vector3d& normal) {
  constexpr double kRoundingRel = 1e-9;
  if (problem.dims == 3) {
    const double za = a_c_m.z() + problem.origin_end_m.z();
    const double zb = b_c_m.z() + problem.origin_end_m.z();
    if ((za < 0.0) != (zb < 0.0)) return zb < 0.0;
    if (std::abs(za - zb) > kRoundingRel * problem.scale_m) return za <= zb;
  }
  Eigen::Vector3d n = normal;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(n[k]) <= kRoundingRel) continue;
    if (n[k] < 0.0) n = -n;
    break;
  }
  return n.dot(a_c_m) >= n.dot(b_c_m);
}

int nearest_to(const std::vector<Refined>& s, int a, int b, const Vec3& prior_c_m) {
  return (s[b].pos_c_m - prior_c_m).norm() < (s[a].pos_c_m - prior_c_m).norm() ? b : a;
}

}  // namespace

Selection select_solution(const CentredProblem& problem, const BeaconGeometry& geometry,
                          const Candidates& candidates, const std::optional<Vec3>& prior_c_m,
                          const OracleOptions& options) {
  const auto& s = candidates.solutions;
  Selection out;
  if (s.empty()) return out;
  // Lowest cost among the converged starts (any start when none converged).
  const auto better = [&](int i, int j) {
    if (s[i].converged != s[j].converged) return s[i].converged;
    return s[i].sum_sq_m2 < s[j].sum_sq_m2;
  };
  int best = 0;
  for (int i = 1; i < static_cast<int>(s.size()); ++i)
    if (better(i, best)) best = i;
  out.primary = best;

  const double sigma2 = problem.range_sigma_m * problem.range_sigma_m;
  const double same_m = 1e-6 * problem.scale_m;  // closer than this: one minimum
  // The best distinct converged minimum other than `best`, if it fits.
  std::optional<int> other;
  for (int i = 0; i < static_cast<int>(s.size()); ++i) {
    if (i == best || !s[i].converged) continue;
    if ((s[i].pos_c_m - s[best].pos_c_m).norm() <= same_m) continue;
    if (!other || s[i].sum_sq_m2 < s[*other].sum_sq_m2) other = i;
  }
  const bool deficient = geometry.rank == problem.dims - 1;
  if (deficient) {
    out.ambiguous = true;
    if (!other) {
      // Both mirror starts met on the line/plane: the two solutions coincide.
      out.mirror = best;
      out.why = problem.dims == 2 ? "beacons collinear (or two replies): mirror solutions coincide"
                                  : "beacons coplanar without depth: mirror solutions coincide";
      return out;
    }
    out.why = problem.dims == 2
                  ? "two replies or collinear beacons at known depth: mirror about their line"
                  : "beacons coplanar and no depth: mirror about their plane";
  } else {
    if (!other || (s[*other].sum_sq_m2 - s[best].sum_sq_m2) / sigma2 > options.ambiguity_chi2)
      return out;
    out.ambiguous = true;
    out.why = "weak geometry: a second, distinct solution fits within the noise";
  }
  int first = best, second = *other;
  if (prior_c_m) {
    first = nearest_to(s, best, *other, *prior_c_m);
  } else if (deficient) {
    first = comes_first(s[best].pos_c_m, s[*other].pos_c_m, problem, geometry.weakest_direction())
                ? best
                : *other;
  }
  second = first == best ? *other : best;
  out.primary = first;
  out.mirror = second;
  return out;
}

GeometryClass classify(const BeaconGeometry& geometry, int dims, const Selection& selection,
                       const Dop& dop, const OracleOptions& options) {
  if (geometry.rank < dims - 1) return GeometryClass::kInsufficient;
  if (selection.ambiguous) return GeometryClass::kAmbiguous;
  if (dop.singular || !(dop.hdop <= options.hdop_threshold)) return GeometryClass::kIllConditioned;
  return GeometryClass::kWellPosed;
}

}  // namespace lblcheck::mlat
