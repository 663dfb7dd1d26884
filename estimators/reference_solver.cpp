#include "estimators/reference_solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "estimators/internal/centred_problem.h"
#include "estimators/internal/gauss_newton.h"
#include "estimators/internal/linearised_start.h"

namespace lblcheck::estimators {
namespace {

constexpr double kSurfaceToleranceM = 1e-6;

std::string printf_reason(const char* fmt, double a, double b = 0.0) {
  char text[LBLCHECK_REASON_LEN];
  std::snprintf(text, sizeof(text), fmt, a, b);
  return text;
}

// Picks one of two mirror roots (see the header for the rule). `note`
// receives the reason a fix from this root carries; `ambiguous` is set when
// both roots are in the water, so that the choice is a convention (the
// prior, the shallower root) and not physics.
Vec3 choose_root(const CentredProblem& p, const RangeSet& ranges, const Vec3& a_local,
                 const Vec3& b_local, std::string& note, bool& ambiguous) {
  if ((a_local - b_local).norm() < kCoincidentM) {
    return a_local;  // vehicle in the beacon plane
  }
  const Vec3 a = p.to_end(a_local), b = p.to_end(b_local);
  const bool a_in_water = a.z() >= -kSurfaceToleranceM, b_in_water = b.z() >= -kSurfaceToleranceM;
  ambiguous = a_in_water && b_in_water;
  if (ranges.has_prior) {
    note = "coplanar beacons without depth: took the root nearer the prior";
    return (a - ranges.prior_end_m).norm() <= (b - ranges.prior_end_m).norm() ? a_local : b_local;
  }
  if (a_in_water != b_in_water) {
    return a_in_water ? a_local : b_local;
  }
  note = "coplanar beacons without depth: took the shallower root (give depth or a prior)";
  return a.z() <= b.z() ? a_local : b_local;
}

// Extra starting points on a thin layout: beacons at a known depth nearly on
// a line, or without a depth nearly on a plane (spread across it under
// kThinRatio of their extent along it). Such a layout has a second, mirror
// minimum across that line or plane, and the across-line offset is poorly
// fixed by the linear start. Returned: the reflections of pos_local_m across
// the layout's line (plane) and across its parallels through the two nearest
// beacons, and pos_local_m's along-line part with the offset +-t from the
// mean of the squared-range equations (|q|^2 = mean r^2 - mean |b|^2 about
// the centroid), as the benchmark's multi-start does. Empty for other layouts.
constexpr double kThinRatio = 0.2;
// Two minima farther apart than this are two roots, not one minimum found
// twice (Gauss-Newton lands on the same minimum to micrometres). Small: next
// to a beacon the two roots lie on its range circle, centimetres apart.
constexpr double kDistinctRootsM = 0.005;
// A second root whose cost exceeds the best by at most this many range
// variances fits "about as well" (3 sigma for one degree of freedom, as the
// benchmark oracle's ambiguity test).
constexpr double kAmbiguityChi2 = 9.0;
constexpr int kMirrorIterations = 300;
std::vector<Vec3> thin_layout_starts(const CentredProblem& p, const Vec3& pos_local_m) {
  if (!pos_local_m.allFinite()) {
    return {};
  }
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double mean_b2 = 0.0, mean_r2 = 0.0;
  for (int i = 0; i < p.count; ++i) {
    Vec3 b = p.beacon_local_m[i];
    double r2 = p.range_m[i] * p.range_m[i];
    if (p.depth_known) {
      r2 -= (p.z_local_m - b.z()) * (p.z_local_m - b.z());  // squared horizontal range
      b.z() = 0.0;
    }
    scatter += b * b.transpose();
    mean_b2 += b.squaredNorm() / p.count;
    mean_r2 += r2 / p.count;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(scatter);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending; at known depth lambda(0) = 0
  const int across = p.depth_known ? 1 : 0;
  if (!(lambda(across) < kThinRatio * kThinRatio * lambda(2))) {
    return {};
  }
  const Vec3 n = eig.eigenvectors().col(across);
  std::vector<Vec3> out;
  // Across the layout's own line (plane), and across the parallels through
  // the two beacons nearest the fix: a near beacon's tightly curved range
  // circle crosses the along-line constraint twice, on either side of its
  // parallel (a far beacon's circle is nearly straight there: no second
  // crossing worth a solve).
  out.emplace_back(pos_local_m - 2.0 * n.dot(pos_local_m) * n);
  std::array<int, LBLCHECK_MAX_BEACONS> order{};
  for (int i = 0; i < p.count; ++i) {
    order[i] = i;
  }
  const auto distance_m = [&](int i) { return (pos_local_m - p.beacon_local_m[i]).norm(); };
  const int nearest = std::min(p.count, 2);
  std::partial_sort(order.begin(), order.begin() + nearest, order.begin() + p.count,
                    [&](int a, int b) { return distance_m(a) < distance_m(b); });
  for (int k = 0; k < nearest; ++k) {
    out.emplace_back(pos_local_m - 2.0 * n.dot(pos_local_m - p.beacon_local_m[order[k]]) * n);
  }
  Vec3 q = pos_local_m;
  if (p.depth_known) {
    q.z() = 0.0;
  }
  const Vec3 along = q - n.dot(q) * n;
  const double t = std::sqrt(std::max(mean_r2 - mean_b2 - along.squaredNorm(), 0.0));
  for (const double sign : {1.0, -1.0}) {
    Vec3 start = along + sign * t * n;
    if (p.depth_known) {
      start.z() = p.z_local_m;
    }
    out.push_back(start);
  }
  return out;
}

ReferenceSolution solve_once(const RangeSet& ranges, const ReferenceSettings& settings) {
  ReferenceSolution out;
  if (ranges.count < 3) {
    out.reason =
        printf_reason(ranges.has_depth ? "%.0f replies: at least 3 are needed with the depth known"
                                       : "%.0f replies: at least 3 are needed without a depth",
                      ranges.count);
    return out;
  }
  const CentredProblem problem = centre(ranges);
  const LinearStart start =
      ranges.has_depth ? linearised_start_2d(problem) : linearised_start_3d(problem);
  if (start.kind == StartKind::kCollinear) {
    out.reason = printf_reason(
        "the %.0f replying beacons are collinear (%.2g m off their line): two mirror solutions",
        ranges.count, start.spread_m);
    return out;
  }
  std::string note;
  bool ambiguous = false;
  Vec3 initial = start.pos_local_m;
  if (start.kind == StartKind::kTwoRoots) {
    initial =
        choose_root(problem, ranges, start.pos_local_m, start.mirror_local_m, note, ambiguous);
  }
  GaussNewtonSettings gn;
  gn.max_iterations = settings.max_iterations;
  GaussNewtonResult solved = gauss_newton(problem, initial, gn);
  // On a thin layout the linear start can land in the wrong one of the two
  // minima, or in a spurious one near a beacon: solve from the extra starts
  // too and keep the best fit (found by the fuzzer on near-collinear layouts:
  // 80x the benchmark's error from the mirror minimum, then 55x from a
  // minimum half a metre from a beacon).
  // A fit to a micrometre is already the global minimum (no second minimum
  // fits better than that on noisy ranges): skip the retries, which would
  // double the cost of every exact ping on a thin layout.
  constexpr double kExactFitM = 1e-6;  // residual RMS of consistent ranges (m)
  if (!(solved.rms_m < kExactFitM)) {
    for (const Vec3& start_local_m : thin_layout_starts(problem, solved.pos_local_m)) {
      const GaussNewtonResult other = gauss_newton(problem, start_local_m, gn);
      if (other.pos_local_m.allFinite() && other.rms_m < solved.rms_m * (1.0 - 1e-9) - 1e-12) {
        solved = other;
      }
    }
    // Replies that do not fit exactly may hide one bad range whose pull
    // leaves a local minimum beside the least-squares one (near a beacon
    // with a late reply, found by the fuzzer against the global oracle):
    // start again from the closed form of every subset without one reply.
    const int needed = ranges.has_depth ? 3 : 4;
    for (int k = 0; k < ranges.count && ranges.count - 1 >= needed; ++k) {
      const CentredProblem subset = centre(without_reply(ranges, k));
      const LinearStart sub_start =
          ranges.has_depth ? linearised_start_2d(subset) : linearised_start_3d(subset);
      if (sub_start.kind == StartKind::kCollinear || !sub_start.pos_local_m.allFinite()) {
        continue;
      }
      const Vec3 start_local_m = problem.to_local(subset.to_end(sub_start.pos_local_m));
      const GaussNewtonResult other = gauss_newton(problem, start_local_m, gn);
      if (other.pos_local_m.allFinite() && other.rms_m < solved.rms_m * (1.0 - 1e-9) - 1e-12) {
        solved = other;
      }
    }
  }
  // On a thin layout the mirror minimum may fit the replies about as well as
  // the best (within the noise): then the replies do not choose. With a prior
  // the root nearer it is taken; either way the fix says AMBIGUOUS.
  // (Exactly coplanar beacons without depth were settled by choose_root.)
  // Every start of the thin-layout retries is tried: near a beacon the
  // mirror root lies on that beacon's small range circle, which the plain
  // reflection across the line can miss.
  if (solved.pos_local_m.allFinite() && start.kind != StartKind::kTwoRoots) {
    const double n = static_cast<double>(ranges.count);
    const double sigma2_m2 = settings.range_sigma_m * settings.range_sigma_m;
    const GaussNewtonResult best = solved;
    // A thin layout's valley is flat along its line: give the mirror solves
    // room to converge rather than stop on the slope.
    GaussNewtonSettings mirror_gn = gn;
    mirror_gn.max_iterations = std::max(gn.max_iterations, kMirrorIterations);
    for (const Vec3& start_local_m : thin_layout_starts(problem, best.pos_local_m)) {
      const GaussNewtonResult mirror = gauss_newton(problem, start_local_m, mirror_gn);
      const double extra_cost_m2 = n * (mirror.rms_m * mirror.rms_m - best.rms_m * best.rms_m);
      // A root above the sea surface is no root: physics has chosen.
      const bool in_water = problem.to_end(mirror.pos_local_m).z() >= 0.0;
      // Only a converged solve is a root: in a flat thin-layout valley an
      // unconverged one stops on the slope, centimetres short of anything.
      if (!mirror.converged || !mirror.pos_local_m.allFinite() || !in_water ||
          (mirror.pos_local_m - best.pos_local_m).norm() <= kDistinctRootsM ||
          extra_cost_m2 > kAmbiguityChi2 * sigma2_m2) {
        continue;
      }
      ambiguous = true;
      note = "beacons nearly on a line: a mirror root fits about as well (give a prior)";
      if (ranges.has_prior) {
        const Vec3 prior_local_m = problem.to_local(ranges.prior_end_m);
        if ((mirror.pos_local_m - prior_local_m).norm() <
            (solved.pos_local_m - prior_local_m).norm()) {
          solved = mirror;
        }
        note = "beacons nearly on a line: two roots fit; took the one nearer the prior";
      }
    }
  }
  out.rms_m = solved.rms_m;
  if (!solved.pos_local_m.allFinite()) {
    out.status = LBLCHECK_ERROR;
    out.reason = "solver produced a non-finite position";
    return out;
  }
  out.status = LBLCHECK_OK;
  out.pos_end_m = problem.to_end(solved.pos_local_m);
  out.covariance_m2 = settings.range_sigma_m * settings.range_sigma_m * solved.normal_inverse;
  for (int i = 0; i < ranges.count; ++i) {
    out.used_beacons |= 1u << ranges.beacon[i];
  }
  out.ambiguous = ambiguous;
  out.reason = std::move(note);
  return out;
}

// Leaving a reply out only helps when the rest still over-determine the fix
// (2 unknowns with the depth, 3 without): otherwise any subset fits exactly.
int replies_to_judge_a_subset(const RangeSet& ranges) {
  return ranges.has_depth ? 3 : 4;
}

}  // namespace

ReferenceSolution solve_reference(const RangeSet& ranges, const ReferenceSettings& settings) {
  ReferenceSolution best = solve_once(ranges, settings);
  if (best.status != LBLCHECK_OK || best.rms_m <= settings.outlier_rms_m) {
    return best;
  }
  const double all_rms_m = best.rms_m;
  if (ranges.count - 1 < replies_to_judge_a_subset(ranges)) {
    ReferenceSolution declined;
    declined.rms_m = all_rms_m;
    declined.reason = printf_reason(
        "ranges inconsistent: residual RMS %.3g m over %.3g m, too few replies to find the outlier",
        all_rms_m, settings.outlier_rms_m);
    return declined;
  }
  ReferenceSolution loo_best;
  loo_best.rms_m = all_rms_m;
  int left_out = -1, consistent_subsets = 0;
  for (int k = 0; k < ranges.count; ++k) {
    ReferenceSolution candidate = solve_once(without_reply(ranges, k), settings);
    if (candidate.status != LBLCHECK_OK) {
      continue;
    }
    if (candidate.rms_m <= settings.outlier_rms_m) {
      ++consistent_subsets;
    }
    if (candidate.rms_m < loo_best.rms_m) {
      loo_best = std::move(candidate);
      left_out = k;
    }
  }
  // The outlier must be identifiable: exactly one subset consistent. With
  // two, small subsets hide errors (3 replies at a known depth leave one
  // degree of freedom) and the "best" one may be metres off.
  if (consistent_subsets > 1) {
    ReferenceSolution declined;
    declined.rms_m = all_rms_m;
    declined.reason = printf_reason(
        "ranges inconsistent: residual RMS %.3g m over %.3g m, outlier not identifiable", all_rms_m,
        settings.outlier_rms_m);
    return declined;
  }
  if (left_out < 0 || loo_best.rms_m > settings.outlier_rms_m) {
    ReferenceSolution declined;
    declined.rms_m = all_rms_m;
    declined.reason = printf_reason(
        "ranges inconsistent: residual RMS %.3g m over %.3g m, no single beacon explains it",
        all_rms_m, settings.outlier_rms_m);
    return declined;
  }
  loo_best.rejected_beacon = ranges.beacon[left_out];
  char text[LBLCHECK_REASON_LEN];
  std::snprintf(text, sizeof(text), "beacon %d rejected as an outlier (RMS %.3g m -> %.3g m)",
                loo_best.rejected_beacon + 1, all_rms_m, loo_best.rms_m);
  loo_best.reason = text;
  return loo_best;
}

}  // namespace lblcheck::estimators
