// Geometry rank of the replying beacons and the closed-form (linearised)
// starting points for the Ceres refinement. Subtracting the mean of the range
// equations |p - q_i|^2 = s_i removes |p|^2 and leaves a linear system in p
// whose matrix is the centred beacon matrix Q; the mean equation itself gives
// |p|^2, which fixes the component along a degenerate direction up to sign:
// those are the two mirror starts, so a mirror is never chosen silently.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "oracle/internal/multilateration_detail.h"

namespace lblcheck::mlat {
namespace {

template <int D>
Eigen::Matrix<double, D, 1> solved_part(const Vec3& v) {
  return v.template head<D>();
}

template <int D>
BeaconGeometry analyse(const CentredProblem& problem, double degenerate_tolerance) {
  using MatD = Eigen::Matrix<double, D, D>;
  MatD scatter = MatD::Zero();
  for (const Vec3& b : problem.beacons_c_m) {
    const auto q = solved_part<D>(b);
    scatter += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<MatD> eig;
  eig.computeDirect(scatter);  // closed form for 2x2 and 3x3: fast, and accurate enough here
  BeaconGeometry g;
  // The eigenvalues of the scatter matrix carry an absolute error of eps * the
  // largest, i.e. a floor of sqrt(eps) on the spread ratio; the spread measured
  // directly along each eigenvector is accurate to eps, so exactly collinear
  // beacons are seen as collinear even after a rotation or a 500 km offset.
  double largest_m = 0.0;
  Eigen::Matrix<double, D, 1> spread_m;
  for (int k = 0; k < D; ++k) {
    const int col = D - 1 - k;  // largest first
    const auto dir = eig.eigenvectors().col(col);
    double sum_sq = 0.0;
    for (const Vec3& b : problem.beacons_c_m) {
      sum_sq += std::pow(dir.dot(solved_part<D>(b)), 2);
    }
    spread_m[k] = std::sqrt(sum_sq);
    g.spread_m2[k] = sum_sq;
    g.directions.col(k).template head<D>() = dir;
    largest_m = std::max(largest_m, spread_m[k]);
  }
  // Centring 500 km coordinates leaves rounding of eps * |origin|; below that
  // the beacons coincide.
  const double floor_m = 1e-10 * std::max(1.0, problem.origin_end_m.norm());
  g.rank = 0;
  if (largest_m > floor_m) {
    for (int k = 0; k < D; ++k) {
      if (spread_m[k] > degenerate_tolerance * largest_m) {
        ++g.rank;
      }
    }
  }
  g.spread_ratio = largest_m > 0.0 ? spread_m.minCoeff() / largest_m : 0.0;
  return g;
}

template <int D>
std::vector<Vec3> starts(const CentredProblem& problem, const BeaconGeometry& geometry,
                         bool multi_start) {
  using VecD = Eigen::Matrix<double, D, 1>;
  const size_t n = problem.beacons_c_m.size();
  // s_i: squared range in the solved coordinates (horizontal at known depth).
  std::vector<double> s(n), q_sq(n);
  double s_mean = 0.0, q_sq_mean = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec3& b = problem.beacons_c_m[i];
    const double dz = D == 2 ? problem.depth_c_m - b.z() : 0.0;
    s[i] = problem.ranges_m[i] * problem.ranges_m[i] - dz * dz;
    q_sq[i] = solved_part<D>(b).squaredNorm();
    s_mean += s[i] / static_cast<double>(n);
    q_sq_mean += q_sq[i] / static_cast<double>(n);
  }
  // Q^T b with b_i = -1/2 [(s_i - mean s) - (|q_i|^2 - mean |q|^2)].
  VecD qtb = VecD::Zero();
  for (size_t i = 0; i < n; ++i) {
    qtb +=
        solved_part<D>(problem.beacons_c_m[i]) * (-0.5 * ((s[i] - s_mean) - (q_sq[i] - q_sq_mean)));
  }
  VecD in_span = VecD::Zero();  // least squares in the non-degenerate directions
  for (int k = 0; k < std::min(geometry.rank, D); ++k) {
    const VecD dir = geometry.directions.col(k).template head<D>();
    in_span += dir * (dir.dot(qtb) / geometry.spread_m2[k]);
  }
  const auto embed = [&](const VecD& p) {
    Vec3 out = Vec3::Zero();
    out.template head<D>() = p;
    if (D == 2) {
      out.z() = problem.depth_c_m;
    }
    return out;
  };
  std::vector<Vec3> out;
  if (geometry.rank == D) {
    out.push_back(embed(in_span));
  }
  if (geometry.rank == D - 1 || (geometry.rank == D && multi_start)) {
    // The weakest direction from the mean equation |p|^2 = mean s - mean |q|^2.
    const int k = D - 1;
    const VecD dir = geometry.directions.col(k).template head<D>();
    VecD strong = in_span;
    if (geometry.rank == D) {
      strong -= dir * dir.dot(in_span);
    }
    const double t_sq = (s_mean - q_sq_mean) - strong.squaredNorm();
    // Off the plane by a hair at least: exactly on it the gradient along the
    // normal vanishes by symmetry and a start there could never leave it.
    const double t = std::max(std::sqrt(std::max(t_sq, 0.0)), 1e-6 * problem.scale_m);
    out.push_back(embed(strong + t * dir));
    out.push_back(embed(strong - t * dir));
    if (geometry.rank == D) {
      // Near a beacon of a thin layout its range sphere crosses the
      // along-layout constraint twice, on either side of the parallel through
      // that beacon: a second minimum the two starts above can miss (found by
      // lblcheck fuzz: a vehicle 6 m from the end beacon of an 870 m line,
      // where noise made the far side the better fit).
      for (const Vec3& b : problem.beacons_c_m) {
        const VecD q = solved_part<D>(b);
        out.push_back(embed(in_span - 2.0 * dir.dot(in_span - q) * dir));
      }
    }
  }
  return out;
}

}  // namespace

Eigen::Vector3d BeaconGeometry::weakest_direction() const {
  return directions.col(dims - 1);
}

BeaconGeometry analyse_geometry(const CentredProblem& problem, double degenerate_tolerance) {
  BeaconGeometry g = problem.dims == 2 ? analyse<2>(problem, degenerate_tolerance)
                                       : analyse<3>(problem, degenerate_tolerance);
  g.dims = problem.dims;
  return g;
}

std::vector<Vec3> closed_form_starts(const CentredProblem& problem, const BeaconGeometry& geometry,
                                     bool multi_start) {
  return problem.dims == 2 ? starts<2>(problem, geometry, multi_start)
                           : starts<3>(problem, geometry, multi_start);
}

Vec3 mirror_about(const Vec3& pos_c_m, const Eigen::Vector3d& normal) {
  // The best-fit line/plane passes through the centroid, the centred origin;
  // in 2-D the normal is horizontal, so the depth is kept.
  return pos_c_m - 2.0 * normal.dot(pos_c_m) * normal;
}

}  // namespace lblcheck::mlat
