// The oracle's global search. A local minimum is proven global, cheaply, in
// the common case; otherwise more starts are solved so that the minimum of
// every other basin that could be lower is found.
//
// The proof. Let C be the best cost found, eps = sqrt(C). Any point p that
// costs at most C has every residual |e_i| <= eps. The range equations
// |p - q_i|^2 = (r_i + e_i)^2 (horizontal at a known depth), differenced
// against their mean, are EXACTLY linear in p (Q p = b(e), Q the centred
// beacon matrix), so p lies within ||b(e) - b(0)|| / sigma_min(Q) of the
// closed-form solution b(0) gives: a ball of radius R = (2 r_max eps +
// eps^2) / (2 sigma_min). If the cost's Hessian is positive definite over
// the whole ball, the cost has one minimum there, which is the one found.
// The Hessian is 2 sum [h_i h_i^T + e_i/d_i (I - h_i h_i^T)] (h_i the unit
// line of sight in the solved coordinates); over the ball h_i h_i^T moves by
// at most R/d_i in norm and e_i/d_i is at least (e_i - R)/(d_i - R), which
// gives a lower bound on its smallest eigenvalue. For a mirror-symmetric
// (degenerate) layout the same holds for the in-span part, and the offset
// from the beacons' line/plane follows from the mean equation; the ball is
// then taken on one side of the line/plane.
//
// The search, when the proof fails (an outlier reply, thin geometry): the
// closed-form solutions of every leave-one-out subset of the replies (where
// a late reply's basin is), the reflections across the beacons' principal
// line/plane and each beacon's parallel, and the discrete local minima of
// the cost on a grid over the region that holds every point costing less
// than C (the ball above, cut to where every range sphere reaches).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "oracle/internal/multilateration_detail.h"

namespace lblcheck::mlat {
namespace {

// Times the convexity check may halve its pieces (at most 8^2 of them in 3-D).
constexpr int kCubeSplits = 2;

// Whether the smallest eigenvalue of the symmetric m exceeds bound: exactly
// when m - bound I is positive definite, which a Cholesky factorisation
// tells in a few flops (and to the rounding of m, where the closed-form
// eigenvalues carry an error of eps times the largest).
template <int D>
bool smallest_eigenvalue_above(const Eigen::Matrix<double, D, D>& m, double bound) {
  if (!m.allFinite() || !std::isfinite(bound)) return false;
  Eigen::Matrix<double, D, D> shifted = m;
  shifted.diagonal().array() -= bound;
  return Eigen::LLT<Eigen::Matrix<double, D, D>>(shifted).info() == Eigen::Success;
}

// Solved coordinates' horizontal distance reach of beacon i's sphere of
// radius range + eps at the solve depth (2-D), or its radius (3-D).
double reach_m(const CentredProblem& problem, size_t i, double eps_m) {
  const double radius_m = problem.ranges_m[i] + eps_m;
  if (problem.dims == 3) return radius_m;
  const double dz_m = problem.depth_c_m - problem.beacons_c_m[i].z();
  return std::sqrt(std::max(0.0, radius_m * radius_m - dz_m * dz_m));
}

// The closed-form fit: in-span solution (z at the depth in 2-D) and, for
// degenerate geometry, the squared offset from the beacons' line/plane.
struct LinearFit {
  Vec3 in_span_c_m = Vec3::Zero();
  double normal_sq_m2 = 0.0;
  double largest_range_m = 0.0;
};

LinearFit linear_fit(const CentredProblem& problem, const BeaconGeometry& geometry) {
  const int d = problem.dims;
  const size_t n = problem.beacons_c_m.size();
  std::vector<double> s(n), q_sq(n);
  double s_mean = 0.0, q_sq_mean = 0.0;
  LinearFit out;
  const auto solved = [&](const Vec3& v) {
    Vec3 o = v;
    if (d == 2) o.z() = 0.0;
    return o;
  };
  for (size_t i = 0; i < n; ++i) {
    const Vec3& b = problem.beacons_c_m[i];
    const double dz = d == 2 ? problem.depth_c_m - b.z() : 0.0;
    s[i] = problem.ranges_m[i] * problem.ranges_m[i] - dz * dz;
    q_sq[i] = solved(b).squaredNorm();
    s_mean += s[i] / static_cast<double>(n);
    q_sq_mean += q_sq[i] / static_cast<double>(n);
    out.largest_range_m = std::max(out.largest_range_m, problem.ranges_m[i]);
  }
  Vec3 qtb = Vec3::Zero();
  for (size_t i = 0; i < n; ++i)
    qtb += solved(problem.beacons_c_m[i]) * (-0.5 * ((s[i] - s_mean) - (q_sq[i] - q_sq_mean)));
  Vec3 in_span = Vec3::Zero();
  const int strong = std::min(geometry.rank, d);
  for (int k = 0; k < strong; ++k) {
    const Vec3 dir = geometry.directions.col(k);
    in_span += dir * (dir.dot(qtb) / geometry.spread_m2[k]);
  }
  out.normal_sq_m2 = (s_mean - q_sq_mean) - in_span.squaredNorm();
  if (d == 2) in_span.z() = problem.depth_c_m;
  out.in_span_c_m = in_span;
  return out;
}

// Smallest singular value of the centred beacon matrix over its rank.
double sigma_min_m(const BeaconGeometry& geometry) {
  return std::sqrt(std::max(0.0, geometry.spread_m2[std::max(geometry.rank, 1) - 1]));
}

// Where every point costing at most eps^2 lies (on the +normal side for
// degenerate geometry): a ball about centre_c_m, and the box [lo, hi] along
// the geometry's directions.
struct Region {
  Vec3 centre_c_m = Vec3::Zero();
  double radius_m = 0.0;
  // Degenerate geometry: the in-span ball and the interval of the squared
  // offset u = t^2 from the line/plane.
  Vec3 in_span_c_m = Vec3::Zero();
  double in_span_radius_m = 0.0;
  double u_lo_m2 = 0.0, u_hi_m2 = 0.0;
  Vec3 lo_m = Vec3::Zero(), hi_m = Vec3::Zero();  // coordinates along geometry.directions
  bool empty = false;
};

Region consistent_region(const CentredProblem& problem, const BeaconGeometry& geometry,
                         double eps_m) {
  const int d = problem.dims;
  const bool deficient = geometry.rank == d - 1;
  const LinearFit fit = linear_fit(problem, geometry);
  // |delta s_i| = |2 r_i e_i + e_i^2| <= 2 r_max eps + eps^2, in norm too.
  // Beacons off the line/plane by rounding add 4 scale * offset (the
  // degenerate direction's spread).
  double ds_m2 = 2.0 * fit.largest_range_m * eps_m + eps_m * eps_m;
  if (deficient) ds_m2 += 4.0 * problem.scale_m * std::sqrt(geometry.spread_m2[d - 1]);
  const double sigma_m = sigma_min_m(geometry);
  // A relative hair for rounding in the closed form.
  const double slack_m = 1e-9 * problem.scale_m;
  const double in_span_radius_m = 0.5 * ds_m2 / sigma_m * (1.0 + 1e-9) + slack_m;
  Region out;
  double normal_lo_m = 0.0, normal_hi_m = 0.0;
  if (deficient) {
    // t^2 = mean s - mean |q|^2 - |a|^2: delta of the mean s plus of |a|^2.
    const double a_m =
        (fit.in_span_c_m - (d == 2 ? Vec3(0, 0, problem.depth_c_m) : Vec3::Zero())).norm();
    const double du_m2 = ds_m2 + 2.0 * a_m * in_span_radius_m + in_span_radius_m * in_span_radius_m;
    out.in_span_c_m = fit.in_span_c_m;
    out.in_span_radius_m = in_span_radius_m;
    out.u_lo_m2 = std::max(0.0, fit.normal_sq_m2 - du_m2);
    out.u_hi_m2 = std::max(0.0, fit.normal_sq_m2 + du_m2);
    normal_lo_m = std::sqrt(std::max(0.0, fit.normal_sq_m2 - du_m2));
    normal_hi_m = std::sqrt(std::max(0.0, fit.normal_sq_m2 + du_m2)) + slack_m;
    out.centre_c_m =
        fit.in_span_c_m + 0.5 * (normal_lo_m + normal_hi_m) * geometry.weakest_direction();
    out.radius_m = std::hypot(in_span_radius_m, 0.5 * (normal_hi_m - normal_lo_m));
  } else {
    out.centre_c_m = fit.in_span_c_m;
    out.radius_m = in_span_radius_m;
  }
  // Box along the geometry's directions: the ball (or in-span ball and
  // offset interval), cut to where every sphere reaches.
  for (int k = 0; k < 3; ++k) {
    if (k >= d) continue;
    const Vec3 dir = geometry.directions.col(k);
    double lo = -1e300, hi = 1e300;
    for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
      const double along = dir.dot(problem.beacons_c_m[i]);
      const double reach = reach_m(problem, i, eps_m);
      lo = std::max(lo, along - reach);
      hi = std::min(hi, along + reach);
    }
    const double c = dir.dot(out.centre_c_m);
    if (deficient && k == d - 1) {
      lo = std::max(lo, normal_lo_m);
      hi = std::min(hi, normal_hi_m);
    } else {
      const double half = deficient ? in_span_radius_m : out.radius_m;
      lo = std::max(lo, c - half);
      hi = std::min(hi, c + half);
    }
    const double pad = 1e-9 * problem.scale_m;
    out.lo_m[k] = lo - pad;
    out.hi_m[k] = hi + pad;
    if (!(out.lo_m[k] <= out.hi_m[k])) out.empty = true;
  }
  return out;
}

// Whether the cost is strictly convex over the ball (the Hessian bound above).
bool convex_over(const CentredProblem& problem, const Vec3& centre_c_m, double radius_m) {
  const int d = problem.dims;
  Eigen::Matrix3d hth = Eigen::Matrix3d::Zero();
  double loss = 0.0;  // what the ball can take off the smallest eigenvalue
  for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
    Vec3 diff = centre_c_m - problem.beacons_c_m[i];
    if (d == 2) diff.z() = problem.depth_c_m - problem.beacons_c_m[i].z();
    const double dist_m = diff.norm();
    if (!(dist_m > radius_m)) return false;  // a beacon (a cone tip) may be inside
    Vec3 h = diff / dist_m;
    if (d == 2) h.z() = 0.0;
    hth += h * h.transpose();
    loss += radius_m / dist_m;
    const double e_lo_m = dist_m - problem.ranges_m[i] - radius_m;
    if (e_lo_m < 0.0) loss += -e_lo_m / (dist_m - radius_m);
  }
  const double bound = loss * (1.0 + 1e-9) + 1e-12;
  if (d == 2) return smallest_eigenvalue_above<2>(hth.topLeftCorner<2, 2>(), bound);
  return smallest_eigenvalue_above<3>(hth, bound);
}

// The same over the cube of half-width half_m about centre_c_m (which holds
// the ball of that radius), cut into 2^dims sub-cubes, and again, up to
// `depth` times where the bound fails: a positive definite Hessian on every
// piece is one on the whole, and the bound's losses shrink with the piece
// while its smallest eigenvalue does not (weakly observed depth).
bool convex_over_cube(const CentredProblem& problem, const Vec3& centre_c_m, double half_m,
                      int depth) {
  const int d = problem.dims;
  if (convex_over(problem, centre_c_m, half_m * std::sqrt(static_cast<double>(d)))) return true;
  if (depth == 0) return false;
  for (int corner = 0; corner < (1 << d); ++corner) {
    Vec3 sub = centre_c_m;
    for (int k = 0; k < d; ++k) sub[k] += ((corner >> k) & 1 ? 0.5 : -0.5) * half_m;
    if (!convex_over_cube(problem, sub, 0.5 * half_m, depth - 1)) return false;
  }
  return true;
}

// Degenerate geometry: whether the cost is strictly convex in (a, u), the
// in-span coordinates and the squared offset from the line/plane, over the
// region's in-span ball times its u interval (the mirror-symmetric solver's
// coordinates, in which the vehicle on the plane is an ordinary minimum).
// There rho_i^2 = |a - a_i|^2 + u + c_i and the Hessian of the cost is
// 2 sum [r_i / (4 rho_i^3) g_i g_i^T + e_i / rho_i diag(I, 0)] with
// g_i = (2 (a - a_i), 1); u is scaled by a length so both parts of g_i are
// lengths. Bounded below as in convex_over: the first term at the centre
// minus how far it can move, the second by its most negative value.
bool convex_symmetric_slice(const CentredProblem& problem, const BeaconGeometry& geometry,
                            const Region& region) {
  const int d = problem.dims;
  const int span = d - 1;
  const Eigen::Vector3d normal = geometry.weakest_direction();
  const auto solved = [&](const Vec3& v) {
    Vec3 o = v;
    if (d == 2) o.z() = 0.0;
    return o;
  };
  const auto in_span = [&](const Vec3& v) {
    Eigen::Vector2d a = Eigen::Vector2d::Zero();
    for (int k = 0; k < span; ++k) a[k] = geometry.directions.col(k).dot(solved(v));
    return a;
  };
  const Eigen::Vector2d a_c = in_span(region.in_span_c_m);
  const double ra = region.in_span_radius_m;
  const double u_c = 0.5 * (region.u_lo_m2 + region.u_hi_m2);
  const double du = 0.5 * (region.u_hi_m2 - region.u_lo_m2);
  const size_t n = problem.beacons_c_m.size();
  std::vector<double> rho_c(n), ds(n), fixed(n);
  std::vector<Eigen::Vector2d> a_i(n);
  double rho_mean = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec3& q = problem.beacons_c_m[i];
    a_i[i] = in_span(q);
    fixed[i] = std::pow(normal.dot(solved(q)), 2);
    if (d == 2) fixed[i] += std::pow(problem.depth_c_m - q.z(), 2);
    const double dist_a = (a_c - a_i[i]).norm();  // unused in-span components are zero
    rho_c[i] = std::sqrt(dist_a * dist_a + u_c + fixed[i]);
    ds[i] = 2.0 * dist_a * ra + ra * ra + du;          // how far rho^2 can move
    if (!(rho_c[i] * rho_c[i] > ds[i])) return false;  // a beacon may be inside
    rho_mean += rho_c[i] / static_cast<double>(n);
  }
  double rho_min = rho_c[0], rho_max = rho_c[0];
  for (double r : rho_c) {
    rho_min = std::min(rho_min, r);
    rho_max = std::max(rho_max, r);
  }
  // Convexity does not depend on how u is scaled, the bound does: near a
  // beacon its small rho wants a small scale, far from all a mean one.
  for (double scale : {2.0 * rho_min, 2.0 * std::sqrt(rho_min * rho_max), 2.0 * rho_mean}) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    double loss = 0.0;
    for (size_t i = 0; i < n; ++i) {
      // g in (a, u / scale): (2 (a - a_i), scale); weight r / (4 rho^3).
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      g.head<2>() = 2.0 * (a_c - a_i[i]);  // (at known depth g[1] is set next)
      g[span] = scale;
      const double r = problem.ranges_m[i];
      const double rho_lo = std::sqrt(rho_c[i] * rho_c[i] - ds[i]);
      const double rho_hi = std::sqrt(rho_c[i] * rho_c[i] + ds[i]);
      const double w_c = r / (4.0 * std::pow(rho_c[i], 3));
      const double w_spread = r / 4.0 * (1.0 / std::pow(rho_lo, 3) - 1.0 / std::pow(rho_hi, 3));
      const double dg = 2.0 * ra, g_max = g.norm() + dg;
      m += w_c * g * g.transpose();
      loss += w_spread * g_max * g_max + w_c * (g.norm() + g_max) * dg;
      const double e_lo = rho_lo - r;
      if (e_lo < 0.0) loss += -e_lo / rho_lo;
    }
    const double bound = loss * (1.0 + 1e-9) + 1e-12;
    if (span == 1 ? smallest_eigenvalue_above<2>(m.topLeftCorner<2, 2>(), bound)
                  : smallest_eigenvalue_above<3>(m, bound))
      return true;
  }
  return false;
}

// The same over the region cut into slices of u (a positive definite Hessian
// on every slice is one on the whole): close to a beacon the weights
// r / rho^3 move too much over the whole u interval for one bound.
bool convex_symmetric(const CentredProblem& problem, const BeaconGeometry& geometry,
                      const Region& region, int depth = 0) {
  if (convex_symmetric_slice(problem, geometry, region)) return true;
  if (depth >= 4) return false;
  Region low = region, high = region;
  low.u_hi_m2 = high.u_lo_m2 = 0.5 * (region.u_lo_m2 + region.u_hi_m2);
  return convex_symmetric(problem, geometry, low, depth + 1) &&
         convex_symmetric(problem, geometry, high, depth + 1);
}

// A problem holding only the replies in `keep`, centred on them; shift_c_m
// takes its coordinates back to the full problem's.
CentredProblem subset(const CentredProblem& problem, const std::vector<int>& keep,
                      Vec3& shift_c_m) {
  CentredProblem out;
  out.dims = problem.dims;
  out.range_sigma_m = problem.range_sigma_m;
  out.scale_m = problem.scale_m;
  shift_c_m = Vec3::Zero();
  for (int i : keep) shift_c_m += problem.beacons_c_m[i] / static_cast<double>(keep.size());
  for (int i : keep) {
    out.beacons_c_m.push_back(problem.beacons_c_m[i] - shift_c_m);
    out.ranges_m.push_back(problem.ranges_m[i]);
    out.beacon_index.push_back(problem.beacon_index[i]);
  }
  out.origin_end_m = problem.origin_end_m + shift_c_m;
  out.depth_c_m = problem.depth_c_m - shift_c_m.z();
  return out;
}

}  // namespace

double cost_bound_m2(const CentredProblem& problem) {
  // Below this an exact fit: a lower minimum could gain less than it.
  return 1e-24 * problem.scale_m * problem.scale_m;
}

bool proven_global(const CentredProblem& problem, const BeaconGeometry& geometry, double cost_m2) {
  if (!(cost_m2 >= 0.0) || !std::isfinite(cost_m2)) return false;
  if (cost_m2 <= cost_bound_m2(problem)) return true;
  const Region region = consistent_region(problem, geometry, std::sqrt(cost_m2));
  if (region.empty) return true;  // nothing costs less (up to rounding)
  if (geometry.rank == problem.dims - 1) {
    return convex_symmetric(problem, geometry, region) ||
           (region.u_lo_m2 > 0.0 && convex_over(problem, region.centre_c_m, region.radius_m));
  }
  return convex_over(problem, region.centre_c_m, region.radius_m) ||
         convex_over_cube(problem, region.centre_c_m, region.radius_m, kCubeSplits);
}

std::vector<Vec3> leave_one_out_starts(const CentredProblem& problem,
                                       const OracleOptions& options) {
  std::vector<Vec3> out;
  const int n = static_cast<int>(problem.beacons_c_m.size());
  if (n < problem.dims + 1) return out;  // a subset would be short of a direction
  for (int skip = 0; skip < n; ++skip) {
    std::vector<int> keep;
    for (int i = 0; i < n; ++i)
      if (i != skip) keep.push_back(i);
    Vec3 shift_c_m;
    const CentredProblem sub = subset(problem, keep, shift_c_m);
    const BeaconGeometry g = analyse_geometry(sub, options.degenerate_tolerance);
    if (g.rank < sub.dims - 1) continue;
    for (const Vec3& s : closed_form_starts(sub, g, false)) out.push_back(s + shift_c_m);
  }
  return out;
}

std::vector<Vec3> grid_starts(const CentredProblem& problem, const BeaconGeometry& geometry,
                              double cost_m2, const std::vector<Vec3>& known_c_m, int max_starts) {
  const int d = problem.dims;
  const Region region = consistent_region(problem, geometry, std::sqrt(cost_m2));
  if (region.empty) return {};
  // About 32 x 32 cells at known depth, 14 x 14 x 14 without; cells are
  // cubes, so a thin region gets fewer along its thin side.
  const double budget = d == 2 ? 1024.0 : 2744.0;
  Vec3 extent = (region.hi_m - region.lo_m).cwiseMax(0.0);
  double volume = 1.0;
  int wide = 0;
  const double longest = extent.head(d).maxCoeff();
  for (int k = 0; k < d; ++k) {
    if (extent[k] > 1e-9 * longest) {
      volume *= extent[k];
      ++wide;
    }
  }
  if (wide == 0) return {region.centre_c_m};
  const double cell_m = std::pow(volume / budget, 1.0 / wide);
  int count[3] = {1, 1, 1};
  for (int k = 0; k < d; ++k)
    count[k] = std::clamp(static_cast<int>(std::ceil(extent[k] / cell_m)), 1, 256);
  const auto point = [&](int i0, int i1, int i2) {
    const int idx[3] = {i0, i1, i2};
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < d; ++k) {
      const double along = region.lo_m[k] + (idx[k] + 0.5) * extent[k] / count[k];
      p += along * geometry.directions.col(k);
    }
    if (d == 2) p.z() = problem.depth_c_m;
    return p;
  };
  const auto flat = [&](int i0, int i1, int i2) { return (i2 * count[1] + i1) * count[0] + i0; };
  const size_t cells = static_cast<size_t>(count[0]) * count[1] * count[2];
  std::vector<double> x_m(cells), y_m(cells), z_m(cells);
  for (int i2 = 0; i2 < count[2]; ++i2)
    for (int i1 = 0; i1 < count[1]; ++i1)
      for (int i0 = 0; i0 < count[0]; ++i0) {
        const Vec3 p = point(i0, i1, i2);
        const int c = flat(i0, i1, i2);
        x_m[c] = p.x();
        y_m[c] = p.y();
        z_m[c] = p.z();
      }
  // The cost of every cell, one reply at a time over all cells (a loop the
  // compiler vectorises; the terms are added in reply order, as
  // sum_sq_residuals_m2 adds them).
  std::vector<double> cost(cells, 0.0);
  for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
    const Vec3& b = problem.beacons_c_m[i];
    const double range_m = problem.ranges_m[i];
    for (size_t c = 0; c < cells; ++c) {
      const double dx = x_m[c] - b.x(), dy = y_m[c] - b.y(), dz = z_m[c] - b.z();
      const double e_m = std::sqrt(dx * dx + dy * dy + dz * dz) - range_m;
      cost[c] += e_m * e_m;
    }
  }
  // Discrete local minima; ties go to the lower index, so one per plateau.
  struct Seed {
    double cost_m2;
    int index;
    Vec3 pos_c_m;
  };
  std::vector<Seed> seeds;
  for (int i2 = 0; i2 < count[2]; ++i2)
    for (int i1 = 0; i1 < count[1]; ++i1)
      for (int i0 = 0; i0 < count[0]; ++i0) {
        const int here = flat(i0, i1, i2);
        bool local = true;
        for (int j2 = std::max(i2 - 1, 0); j2 <= std::min(i2 + 1, count[2] - 1) && local; ++j2)
          for (int j1 = std::max(i1 - 1, 0); j1 <= std::min(i1 + 1, count[1] - 1) && local; ++j1)
            for (int j0 = std::max(i0 - 1, 0); j0 <= std::min(i0 + 1, count[0] - 1); ++j0) {
              const int there = flat(j0, j1, j2);
              if (cost[there] < cost[here] || (cost[there] == cost[here] && there < here)) {
                local = false;
                break;
              }
            }
        if (local) seeds.push_back({cost[here], here, point(i0, i1, i2)});
      }
  std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) {
    return a.cost_m2 != b.cost_m2 ? a.cost_m2 < b.cost_m2 : a.index < b.index;
  });
  // A seed in a known minimum's cell neighbourhood is that minimum's basin.
  double diag_m = 0.0;
  for (int k = 0; k < d; ++k) diag_m += std::pow(extent[k] / count[k], 2);
  diag_m = std::sqrt(diag_m);
  // A lower minimum p_g (all |e_i| <= eps) has a grid point within half a
  // diagonal delta, where each |e_i| grows by delta at most: it costs at most
  // C + 2 delta sum|e_i| + n delta^2 <= C + 2 delta sqrt(n C) + n delta^2, and
  // the discrete local minimum it leads down to no more. Costlier seeds (the
  // region's rim) are no lower minimum's.
  const double n = static_cast<double>(problem.beacons_c_m.size());
  const double delta_m = 0.5 * diag_m;
  const double seed_bound_m2 =
      cost_m2 + 2.0 * delta_m * std::sqrt(n * cost_m2) + n * delta_m * delta_m;
  std::vector<Vec3> out;
  for (const Seed& s : seeds) {
    if (static_cast<int>(out.size()) >= max_starts || s.cost_m2 > seed_bound_m2) break;
    bool known = false;
    for (const Vec3& k : known_c_m) known = known || (k - s.pos_c_m).norm() <= 1.5 * diag_m;
    if (!known) out.push_back(s.pos_c_m);
  }
  return out;
}

}  // namespace lblcheck::mlat
