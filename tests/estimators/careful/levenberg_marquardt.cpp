// Test plugin `careful_lm`: a second correct least-squares estimator, written
// independently of builtin:reference (its own start, its own solver), used as
// a control: whatever lblcheck's fuzz properties report against it is either
// a true error of this code or a false alarm of the harness.
//
//   - Solver: Eigen's unsupported Levenberg-Marquardt on the range residuals
//     |p - b_i| - r_i with an analytic Jacobian; 2-D (x, y at the depth
//     reading) when the ping has a depth, 3-D otherwise. Everything is solved
//     in coordinates centred on the replying beacons' mean, so that layouts
//     offset by thousands of km (UTM-size numbers) lose no precision.
//   - Starts: linear least squares on the squared ranges differenced against
//     their mean (not against the first beacon), its two spherical-intersection
//     completions along the layout's weakest direction, its reflection across
//     the beacons' principal line (2-D) or plane (3-D), and points on every
//     beacon's range circle (sphere). The lowest cost wins; every distinct
//     minimum is kept to judge ambiguity.
//   - Ambiguity: another distinct minimum within a chi-square margin of the
//     best is a second root. The prior picks the nearer one; physics (a root
//     above the surface) may force the choice; else the shallower root (3-D)
//     or the better fit. LBLCHECK_FLAG_AMBIGUOUS whenever the replies or
//     physics did not force it.
//   - Outliers: an inconsistent fit with a reply to spare is retried without
//     each reply; exactly one consistent subset is used (LBLCHECK_FLAG_OUTLIER),
//     otherwise NO_FIX: never a silent large error.
//   - Covariance sigma^2 (J^T J)^-1 at the fix on every OK fix; where that
//     linearisation is untrustworthy (it changes by over 10 % within 2 sigma
//     along its weakest direction) the largest of those along it, and an
//     AMBIGUOUS fix adds the likelihood-weighted spread to the other root.
//   - Deterministic and stateless: no randomness, no use of t_s, no memory.
#include <unsupported/Eigen/LevenbergMarquardt>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "estimators/internal/abi_adapter.h"
#include "estimators/internal/fix_result.h"
#include "lblcheck/estimator_abi.h"

namespace {

using lblcheck::Vec3;
using lblcheck::estimators::AbiAdapter;
using lblcheck::estimators::accept;
using lblcheck::estimators::decline;

// Beacons closer than this cannot be told apart by their ranges.
constexpr double kCoincidentM = 1e-3;
// Two minima closer than this are the same root (noise moves a root by mm).
constexpr double kDistinctRootM = 0.05;
// A second minimum whose cost exceeds the best by less than this (in units of
// sigma^2, a likelihood-ratio of 3 sigma) fits the replies about as well.
constexpr double kAmbiguityChi2 = 9.0;
// Costs this close (relative) are a tie: the replies cannot rank the roots.
constexpr double kTieChi2 = 1e-6;
// J^T J worse conditioned than this: a direction the replies do not fix.
constexpr double kSingularCondition = 1e-12;

struct Options {
  double range_sigma_m = 0.015;  // used when the config does not state the timing noise
  double outlier_rms_m = 0.0;    // 0: max(5 sigma, 0.5 m)
  double max_range_m = 1e5;      // longer ranges (and deeper depths) are absurd: invalid input
};

struct Reply {
  int beacon = 0;  // config index
  Vec3 pos_m;      // beacon position, centred on the problem's centre
  double range_m;  // one-way slant range
};

// One solve: the replies used, in centred coordinates.
struct Problem {
  std::vector<Reply> replies;
  Vec3 centre_m = Vec3::Zero();  // absolute position of the centred origin
  bool has_depth = false;
  double depth_c_m = 0.0;  // depth reading minus centre z
  bool has_prior = false;
  Vec3 prior_c_m = Vec3::Zero();
  double sigma_m = 0.015;

  int dims() const { return has_depth ? 2 : 3; }
  Vec3 point(const Eigen::VectorXd& x) const {
    return has_depth ? Vec3(x(0), x(1), depth_c_m) : Vec3(x(0), x(1), x(2));
  }
  Eigen::VectorXd params(const Vec3& p) const {
    Eigen::VectorXd x(dims());
    x(0) = p.x();
    x(1) = p.y();
    if (!has_depth) x(2) = p.z();
    return x;
  }
  double cost_m2(const Vec3& p) const {
    double sum = 0.0;
    for (const Reply& r : replies) {
      const double e = (p - r.pos_m).norm() - r.range_m;
      sum += e * e;
    }
    return sum;
  }
  // Rows: d residual_i / d params, at p.
  Eigen::MatrixXd jacobian(const Vec3& p) const {
    Eigen::MatrixXd j(static_cast<int>(replies.size()), dims());
    for (size_t i = 0; i < replies.size(); ++i) {
      const Vec3 d = p - replies[i].pos_m;
      const double n = d.norm();
      // At a beacon the range has no gradient; a zero row keeps LM finite.
      const Vec3 g = n > 1e-12 ? Vec3(d / n) : Vec3::Zero();
      for (int c = 0; c < dims(); ++c) j(static_cast<int>(i), c) = g(c);
    }
    return j;
  }
};

struct RangeFunctor : Eigen::DenseFunctor<double> {
  explicit RangeFunctor(const Problem& p)
      : Eigen::DenseFunctor<double>(p.dims(), static_cast<int>(p.replies.size())), problem(&p) {}
  int operator()(const InputType& x, ValueType& fvec) const {
    const Vec3 p = problem->point(x);
    for (size_t i = 0; i < problem->replies.size(); ++i)
      fvec(static_cast<int>(i)) =
          (p - problem->replies[i].pos_m).norm() - problem->replies[i].range_m;
    return 0;
  }
  int df(const InputType& x, JacobianType& fjac) const {
    fjac = problem->jacobian(problem->point(x));
    return 0;
  }
  const Problem* problem;
};

struct Minimum {
  Vec3 pos_c_m;
  double cost_m2;
};

// Runs LM from start_c_m; false when it did not converge (then no minimum).
bool local_minimum(const Problem& problem, const Vec3& start_c_m, Minimum& out) {
  Eigen::VectorXd x = problem.params(start_c_m);
  if (!x.allFinite()) return false;
  if (problem.cost_m2(problem.point(x)) == 0.0) {  // already exact: LM would divide by 0
    out = {problem.point(x), 0.0};
    return true;
  }
  RangeFunctor functor(problem);
  Eigen::LevenbergMarquardt<RangeFunctor> lm(functor);
  // Tight tolerances: exact replies must give the fix to well under 1 mm,
  // also when it lies kilometres from the centre.
  lm.setXtol(1e-13);
  lm.setFtol(1e-15);
  lm.setGtol(0.0);
  lm.setMaxfev(400);
  const Eigen::LevenbergMarquardtSpace::Status status = lm.minimize(x);
  if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters ||
      status == Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation || !x.allFinite())
    return false;
  out = {problem.point(x), problem.cost_m2(problem.point(x))};
  return true;
}

// Principal axes of the beacons (horizontal only in 2-D), largest first.
Eigen::Matrix3d principal_axes(const Problem& problem) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Reply& r : problem.replies) {
    Vec3 b = r.pos_m;
    if (problem.has_depth) b.z() = 0.0;
    scatter += b * b.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Eigen::Matrix3d axes;
  for (int c = 0; c < 3; ++c) axes.col(c) = eig.eigenvectors().col(2 - c);
  return axes;
}

// Starts for LM (see the file comment). Without beacon_starts only the
// closed-form ones and `extra_c_m`: for the leave-one-out subsets, seeded
// with the full set's minima, so that 16 subsets of 16 beacons in 3-D stay
// well inside a per-fix deadline.
std::vector<Vec3> starts(const Problem& problem, bool beacon_starts,
                         const std::vector<Vec3>& extra_c_m) {
  const int n = static_cast<int>(problem.replies.size());
  const int k = problem.dims();
  double mean_b2 = 0.0, mean_r2 = 0.0;
  for (const Reply& r : problem.replies) {
    mean_b2 += r.pos_m.squaredNorm() / n;
    mean_r2 += r.range_m * r.range_m / n;
  }
  // |p - b_i|^2 = r_i^2 minus its mean over i; the beacons' mean is the
  // origin, so |p|^2 drops out: 2 b_i . p = |b_i|^2 - <|b|^2> - r_i^2 + <r^2>.
  Eigen::MatrixXd a(n, k);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) {
    const Reply& r = problem.replies[i];
    for (int c = 0; c < k; ++c) a(i, c) = 2.0 * r.pos_m(c);
    rhs(i) = r.pos_m.squaredNorm() - mean_b2 - r.range_m * r.range_m + mean_r2;
    if (problem.has_depth) rhs(i) -= 2.0 * r.pos_m.z() * problem.depth_c_m;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  std::vector<Vec3> out;
  const auto full_point = [&](const Eigen::VectorXd& x) {
    Vec3 p(x(0), x(1), problem.has_depth ? problem.depth_c_m : x(2));
    return p;
  };
  if (s(0) <= 0.0) return out;
  // Solution in the well-determined directions only, then the weakest
  // direction from the mean equation |p|^2 = <r^2> - <|b|^2>: the two
  // spherical-intersection roots, which are the mirror roots of a line or plane.
  Eigen::VectorXd truncated = Eigen::VectorXd::Zero(k);
  for (int c = 0; c < k - 1; ++c)
    if (s(c) > 1e-9 * s(0))
      truncated += svd.matrixV().col(c) * (svd.matrixU().col(c).dot(rhs) / s(c));
  const Eigen::VectorXd weak = svd.matrixV().col(k - 1);
  double radius2 = mean_r2 - mean_b2 - truncated.squaredNorm();
  if (problem.has_depth) radius2 -= problem.depth_c_m * problem.depth_c_m;
  const double t = std::sqrt(std::max(radius2, 0.0));
  out.push_back(full_point(truncated + t * weak));
  out.push_back(full_point(truncated - t * weak));
  if (s(k - 1) > 1e-9 * s(0)) {
    const Eigen::VectorXd x = truncated + weak * (svd.matrixU().col(k - 1).dot(rhs) / s(k - 1));
    const Vec3 p = full_point(x);
    out.push_back(p);
    // The reflection across the principal line (2-D) or plane (3-D): the
    // cost's mirror minimum on thin layouts.
    const Eigen::Matrix3d axes = principal_axes(problem);
    Vec3 mirrored = p;
    if (problem.has_depth) {
      const Vec3 u = axes.col(0);
      Vec3 h(p.x(), p.y(), 0.0);
      h = 2.0 * h.dot(u) * u - h;
      mirrored = Vec3(h.x(), h.y(), p.z());
    } else {
      const Vec3 normal = axes.col(2);
      mirrored = p - 2.0 * p.dot(normal) * normal;
    }
    out.push_back(mirrored);
  }
  out.insert(out.end(), extra_c_m.begin(), extra_c_m.end());
  if (!beacon_starts) return out;
  // Points on every beacon's range circle (sphere): the minima near a beacon.
  static const std::array<Vec3, 14> kDirections = [] {
    std::array<Vec3, 14> d{};
    int i = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
        Vec3 v = Vec3::Zero();
        v(axis) = sign;
        d[i++] = v;
      }
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2)
        for (int sz = -1; sz <= 1; sz += 2) d[i++] = Vec3(sx, sy, sz).normalized();
    return d;
  }();
  for (const Reply& r : problem.replies) {
    if (problem.has_depth) {
      const double dz = problem.depth_c_m - r.pos_m.z();
      const double h = std::sqrt(std::max(r.range_m * r.range_m - dz * dz, 0.0));
      for (int a = 0; a < 8; ++a) {
        const double angle = a * M_PI / 4.0;
        out.push_back(Vec3(r.pos_m.x() + h * std::cos(angle), r.pos_m.y() + h * std::sin(angle),
                           problem.depth_c_m));
      }
    } else {
      for (const Vec3& d : kDirections) out.push_back(r.pos_m + r.range_m * d);
    }
  }
  return out;
}

// Every distinct local minimum found from the starts, best first.
std::vector<Minimum> minima(const Problem& problem, bool beacon_starts,
                            const std::vector<Vec3>& extra_c_m) {
  std::vector<Minimum> found;
  for (const Vec3& start : starts(problem, beacon_starts, extra_c_m)) {
    Minimum m;
    if (!local_minimum(problem, start, m)) continue;
    bool merged = false;
    for (Minimum& f : found) {
      if ((f.pos_c_m - m.pos_c_m).norm() < kDistinctRootM) {
        if (m.cost_m2 < f.cost_m2) f = m;
        merged = true;
        break;
      }
    }
    if (!merged) found.push_back(m);
  }
  std::sort(found.begin(), found.end(),
            [](const Minimum& a, const Minimum& b) { return a.cost_m2 < b.cost_m2; });
  return found;
}

// Between two roots the replies cannot rank (exact tie): a rule that moves
// with the layout under rotation, translation and beacon order. The roots
// are mirrored across the beacons' principal line; orient the line by the
// skewness of the beacons along it and take the root on its left.
bool left_of_principal_line(const Problem& problem, const Vec3& p) {
  const Eigen::Matrix3d axes = principal_axes(problem);
  Vec3 u = axes.col(0);
  u.z() = 0.0;
  double skew = 0.0, spread = 0.0;
  for (const Reply& r : problem.replies) {
    const double s = r.pos_m.dot(u);
    skew += s * s * s;
    spread += s * s;
  }
  const double scale = std::pow(std::max(spread, 1e-300), 1.5);
  const bool symmetric = std::fabs(skew) <= 1e-9 * scale;
  // A symmetric layout has no intrinsic orientation: fall back to the frame.
  if (symmetric ? (u.x() < 0.0 || (u.x() == 0.0 && u.y() < 0.0)) : skew < 0.0) u = -u;
  return u.x() * p.y() - u.y() * p.x() > 0.0;
}

struct Solution {
  lblcheck_status status = LBLCHECK_NO_FIX;
  Vec3 pos_c_m = Vec3::Zero();
  double cost_m2 = 0.0;
  uint32_t flags = 0;
  std::string reason;
  std::vector<Vec3> minima_abs_m;  // every distinct minimum found, absolute
  // When AMBIGUOUS: the other root most likely given the replies (centred),
  // and its weight in the two-root mixture, for an honest covariance.
  Vec3 other_root_c_m = Vec3::Zero();
  double other_weight = 0.0;
};

// The least-squares fix of one set of replies, ambiguity resolved.
Solution solve(const Problem& problem, bool beacon_starts = true,
               const std::vector<Vec3>& extra_abs_m = {}) {
  Solution out;
  std::vector<Vec3> extra_c_m;
  for (const Vec3& p : extra_abs_m) extra_c_m.push_back(p - problem.centre_m);
  const std::vector<Minimum> found = minima(problem, beacon_starts, extra_c_m);
  for (const Minimum& m : found) out.minima_abs_m.push_back(m.pos_c_m + problem.centre_m);
  if (found.empty()) {
    out.reason = "Levenberg-Marquardt converged from no start";
    return out;
  }
  const double sigma2 = problem.sigma_m * problem.sigma_m;
  std::vector<Minimum> roots{found.front()};
  for (size_t i = 1; i < found.size(); ++i)
    if ((found[i].cost_m2 - found.front().cost_m2) / sigma2 <= kAmbiguityChi2)
      roots.push_back(found[i]);
  out.status = LBLCHECK_OK;
  out.pos_c_m = roots.front().pos_c_m;
  out.cost_m2 = roots.front().cost_m2;
  if (roots.size() == 1) return out;
  // Physics: without a depth reading a root above the surface is impossible
  // (a margin of 3 sigma keeps a noisy fix of a vehicle at the surface).
  if (!problem.has_depth) {
    const double surface_c_m = -problem.centre_m.z() - 3.0 * problem.sigma_m;
    std::vector<Minimum> possible;
    for (const Minimum& m : roots)
      if (m.pos_c_m.z() >= surface_c_m) possible.push_back(m);
    if (!possible.empty()) roots = possible;
    if (roots.size() == 1) {
      out.pos_c_m = roots.front().pos_c_m;
      out.cost_m2 = roots.front().cost_m2;
      out.reason = "the other root is above the surface";
      return out;
    }
  }
  out.flags |= LBLCHECK_FLAG_AMBIGUOUS;
  const Minimum* chosen = &roots.front();
  if (problem.has_prior) {
    for (const Minimum& m : roots)
      if ((m.pos_c_m - problem.prior_c_m).norm() < (chosen->pos_c_m - problem.prior_c_m).norm())
        chosen = &m;
    out.reason = "two roots: the one nearer the prior";
  } else {
    const Minimum* shallowest = &roots.front();
    double deepest_c_m = roots.front().pos_c_m.z();
    for (const Minimum& m : roots) {
      if (m.pos_c_m.z() < shallowest->pos_c_m.z()) shallowest = &m;
      deepest_c_m = std::max(deepest_c_m, m.pos_c_m.z());
    }
    if (!problem.has_depth && deepest_c_m - shallowest->pos_c_m.z() > kDistinctRootM) {
      chosen = shallowest;
      out.reason = "two roots: the shallower one";
    } else if (roots.size() >= 2 && (roots[1].cost_m2 - roots[0].cost_m2) / sigma2 <= kTieChi2) {
      // The replies cannot rank them: a rule invariant under the harness's moves.
      const bool first_left = left_of_principal_line(problem, roots[0].pos_c_m);
      chosen = first_left ? &roots[0] : &roots[1];
      out.reason = "two roots: an exact tie, the one left of the beacon line";
    } else {
      out.reason = "two roots: the better fit";
    }
  }
  out.pos_c_m = chosen->pos_c_m;
  out.cost_m2 = chosen->cost_m2;
  const Minimum* other = nullptr;
  for (const Minimum& m : roots)
    if (&m != chosen && (other == nullptr || m.cost_m2 < other->cost_m2)) other = &m;
  out.other_root_c_m = other->pos_c_m;
  // Likelihood weight of the other root against the chosen one.
  out.other_weight = 1.0 / (1.0 + std::exp(0.5 * (other->cost_m2 - chosen->cost_m2) / sigma2));
  return out;
}

// sigma^2 (J^T J)^-1 at p, or false where J^T J is singular.
bool linear_covariance(const Problem& problem, const Vec3& p_c_m, Eigen::MatrixXd& cov_m2) {
  const Eigen::MatrixXd j = problem.jacobian(p_c_m);
  const Eigen::MatrixXd jtj = j.transpose() * j;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jtj);
  const double max_eig = eig.eigenvalues().maxCoeff();
  if (!(eig.eigenvalues().minCoeff() > kSingularCondition * max_eig)) return false;
  cov_m2 = problem.sigma_m * problem.sigma_m * jtj.inverse();
  return true;
}

// The fix's covariance. Normally sigma^2 (J^T J)^-1 at the fix. Where the
// geometry is so weak that this matrix changes by more than 10 % across the
// 2-sigma interval along its weakest direction (thin layouts, the vehicle
// near the beacons' line), the linearisation at a noisy fix cannot be
// trusted (noise that pushes the fix off the line also makes J look
// stronger): the largest of the three along that direction is given. An
// ambiguous fix adds the spread to the other root, weighted by its likelihood.
bool fix_covariance(const Problem& problem, const Solution& fix, Eigen::MatrixXd& cov_m2) {
  if (!linear_covariance(problem, fix.pos_c_m, cov_m2)) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov_m2);
  const Eigen::VectorXd weak = eig.eigenvectors().col(cov_m2.rows() - 1);
  const double weak_var_m2 = eig.eigenvalues()(cov_m2.rows() - 1);
  double largest_m2 = weak_var_m2;
  Eigen::MatrixXd candidate;
  for (const double side : {-2.0, 2.0}) {
    Vec3 p = fix.pos_c_m;
    for (int c = 0; c < problem.dims(); ++c) p(c) += side * std::sqrt(weak_var_m2) * weak(c);
    if (!linear_covariance(problem, p, candidate)) continue;
    const double along_m2 = weak.dot(candidate * weak);
    if (along_m2 > 1.1 * weak_var_m2 && along_m2 > largest_m2) {
      largest_m2 = along_m2;
      cov_m2 = candidate;
    }
  }
  if (fix.other_weight > 0.0) {
    const Vec3 d = fix.other_root_c_m - fix.pos_c_m;
    const Eigen::VectorXd dk = d.head(problem.dims());
    cov_m2 += fix.other_weight * dk * dk.transpose();
  }
  return true;
}

class CarefulLm {
 public:
  static std::unique_ptr<CarefulLm> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<CarefulLm>();
    if (config.num_beacons < 1 || config.num_beacons > LBLCHECK_MAX_BEACONS) {
      error = "beacon count " + std::to_string(config.num_beacons) + " outside 1..16";
      return nullptr;
    }
    for (uint32_t o = 0; o < config.num_options && o < LBLCHECK_MAX_OPTIONS; ++o) {
      const std::string key(config.options[o].key,
                            strnlen(config.options[o].key, LBLCHECK_OPTION_LEN));
      const std::string text(config.options[o].value,
                             strnlen(config.options[o].value, LBLCHECK_OPTION_LEN));
      double* target = key == "range_sigma_m"   ? &self->options_.range_sigma_m
                       : key == "outlier_rms_m" ? &self->options_.outlier_rms_m
                       : key == "max_range_m"   ? &self->options_.max_range_m
                                                : nullptr;
      if (target == nullptr) {
        error = "unknown option '" + key + "' (known: range_sigma_m, outlier_rms_m, max_range_m)";
        return nullptr;
      }
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || end == nullptr || *end != '\0' || !std::isfinite(value) || value < 0.0 ||
          (value == 0.0 && key != "outlier_rms_m")) {
        error = "option '" + key + "': '" + text + "' is not a positive finite number";
        return nullptr;
      }
      *target = value;
    }
    if (!std::isfinite(config.sound_speed_mps) || config.sound_speed_mps <= 0.0) {
      error = "sound speed must be finite and positive";
      return nullptr;
    }
    for (uint32_t i = 0; i < config.num_beacons && i < LBLCHECK_MAX_BEACONS; ++i) {
      const double turnaround_s = config.beacon_turnaround_s[i];
      if (!std::isfinite(turnaround_s) || turnaround_s < 0.0) {
        error = "beacon " + std::to_string(i + 1) + ": turnaround must be finite and not negative";
        return nullptr;
      }
      self->turnaround_s_[i] = turnaround_s;
    }
    self->count_ = static_cast<int>(config.num_beacons);
    for (int i = 0; i < self->count_; ++i) {
      const lblcheck_beacon& b = config.beacons[i];
      self->beacons_m_[i] = Vec3(b.x_m, b.y_m, b.z_m);
      if (!self->beacons_m_[i].allFinite()) {
        error = "beacon " + std::to_string(i + 1) + " has a non-finite position";
        return nullptr;
      }
      for (int j = 0; j < i; ++j)
        if ((self->beacons_m_[i] - self->beacons_m_[j]).norm() < kCoincidentM) {
          error = "beacons " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                  " coincide: their ranges cannot be told apart";
          return nullptr;
        }
    }
    self->sound_speed_mps_ = config.sound_speed_mps;
    const bool stated = std::isfinite(config.timing_sigma_s) && config.timing_sigma_s > 0.0;
    self->sigma_m_ =
        stated ? config.timing_sigma_s * config.sound_speed_mps : self->options_.range_sigma_m;
    return self;
  }

  void reset() {}  // stateless: nothing to forget

  void fix(const lblcheck_ping& ping, lblcheck_fix& out) const {
    if (static_cast<int>(ping.num_beacons) != count_) {
      decline(out, LBLCHECK_INVALID_INPUT, "ping beacon count differs from the configuration");
      return;
    }
    if (ping.has_depth &&
        (!std::isfinite(ping.depth_m) || std::fabs(ping.depth_m) > options_.max_range_m)) {
      decline(out, LBLCHECK_INVALID_INPUT, "depth reading is not finite or absurd");
      return;
    }
    if (ping.has_prior && !(std::isfinite(ping.prior_x_m) && std::isfinite(ping.prior_y_m) &&
                            std::isfinite(ping.prior_z_m))) {
      decline(out, LBLCHECK_INVALID_INPUT, "prior is not finite");
      return;
    }
    std::vector<int> replied;
    std::array<double, LBLCHECK_MAX_BEACONS> range_m{};
    for (int i = 0; i < count_; ++i) {
      const double twtt_s = ping.twtt_s[i];
      if (std::isnan(twtt_s)) continue;  // no reply
      range_m[i] = 0.5 * (twtt_s - turnaround_s_[i]) * sound_speed_mps_;
      if (!std::isfinite(range_m[i]) || range_m[i] <= 0.0 || range_m[i] > options_.max_range_m) {
        char text[LBLCHECK_REASON_LEN];
        std::snprintf(text, sizeof(text), "beacon %d: reply time %g s gives no usable range", i + 1,
                      twtt_s);
        decline(out, LBLCHECK_INVALID_INPUT, text);
        return;
      }
      replied.push_back(i);
    }
    if (replied.size() < 3) {
      decline(out, LBLCHECK_NO_FIX, "fewer than 3 replies: the position is not determined");
      return;
    }
    const Problem all = make_problem(ping, replied, range_m);
    Solution best = solve(all);
    uint32_t used = mask(replied);
    if (best.status != LBLCHECK_OK) {
      decline(out, best.status, best.reason);
      return;
    }
    const double limit_m =
        options_.outlier_rms_m > 0.0 ? options_.outlier_rms_m : std::max(5.0 * sigma_m_, 0.5);
    const double rms_m = std::sqrt(best.cost_m2 / static_cast<double>(replied.size()));
    Problem chosen = all;
    if (rms_m > limit_m) {
      // Leave-one-out needs a subset that can still show inconsistency.
      if (static_cast<int>(replied.size()) < all.dims() + 2) {
        char text[LBLCHECK_REASON_LEN];
        std::snprintf(text, sizeof(text),
                      "inconsistent replies (residual RMS %.3g m) and none to spare", rms_m);
        decline(out, LBLCHECK_NO_FIX, text);
        return;
      }
      int consistent = 0, rejected = -1;
      Solution kept;
      Problem kept_problem;
      for (size_t k = 0; k < replied.size(); ++k) {
        std::vector<int> subset = replied;
        subset.erase(subset.begin() + static_cast<std::ptrdiff_t>(k));
        Problem sub = make_problem(ping, subset, range_m);
        Solution s = solve(sub, false, best.minima_abs_m);
        if (s.status != LBLCHECK_OK) continue;
        if (std::sqrt(s.cost_m2 / static_cast<double>(subset.size())) > limit_m) continue;
        ++consistent;
        rejected = replied[k];
        kept = s;
        kept_problem = std::move(sub);
      }
      if (consistent != 1) {
        char text[LBLCHECK_REASON_LEN];
        std::snprintf(text, sizeof(text),
                      "inconsistent replies (residual RMS %.3g m); %d consistent subsets", rms_m,
                      consistent);
        decline(out, LBLCHECK_NO_FIX, text);
        return;
      }
      // The quick subset solves may miss a second root: solve the kept one thoroughly.
      best = solve(kept_problem, true, kept.minima_abs_m);
      if (best.status != LBLCHECK_OK) {
        decline(out, best.status, best.reason);
        return;
      }
      best.flags |= LBLCHECK_FLAG_OUTLIER;
      chosen = std::move(kept_problem);
      used &= ~(1u << rejected);
      best.reason = "beacon " + std::to_string(rejected + 1) + " rejected as an outlier";
    }
    // A singular J^T J means a direction the replies do not determine: no
    // fix, never a made-up one.
    Eigen::MatrixXd cov;
    if (!fix_covariance(chosen, best, cov)) {
      decline(out, LBLCHECK_NO_FIX, "singular geometry: the replies leave a direction free");
      return;
    }
    accept(out, Vec3(best.pos_c_m + chosen.centre_m), best.reason);
    out.has_covariance = 1;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        out.covariance[3 * r + c] = (r < all.dims() && c < all.dims()) ? cov(r, c) : 0.0;
    out.flags = best.flags;
    out.used_beacons = used;
  }

 private:
  static uint32_t mask(const std::vector<int>& beacons) {
    uint32_t m = 0;
    for (int b : beacons) m |= 1u << b;
    return m;
  }

  Problem make_problem(const lblcheck_ping& ping, const std::vector<int>& replied,
                       const std::array<double, LBLCHECK_MAX_BEACONS>& range_m) const {
    Problem p;
    for (int b : replied) p.centre_m += beacons_m_[b];
    p.centre_m /= static_cast<double>(replied.size());
    for (int b : replied) p.replies.push_back(Reply{b, beacons_m_[b] - p.centre_m, range_m[b]});
    p.has_depth = ping.has_depth != 0;
    p.depth_c_m = ping.depth_m - p.centre_m.z();
    p.has_prior = ping.has_prior != 0;
    p.prior_c_m = Vec3(ping.prior_x_m, ping.prior_y_m, ping.prior_z_m) - p.centre_m;
    if (p.has_depth) p.prior_c_m.z() = p.depth_c_m;  // the prior's depth is moot at known depth
    p.sigma_m = sigma_m_;
    return p;
  }

  Options options_;
  int count_ = 0;
  std::array<Vec3, LBLCHECK_MAX_BEACONS> beacons_m_{};
  double sound_speed_mps_ = 0.0;
  std::array<double, LBLCHECK_MAX_BEACONS> turnaround_s_{};  // per beacon
  double sigma_m_ = 0.015;
};

}  // namespace

// The table by hand: AbiAdapter::table() has no parameter for the appended
// capabilities, and this estimator declares them.
extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) {
  static const lblcheck_estimator_api kTable = [] {
    lblcheck_estimator_api table = AbiAdapter<CarefulLm>::table("careful_lm", "1.0.0");
    table.capabilities = LBLCHECK_CAP_STATELESS | LBLCHECK_CAP_USES_PRIOR |
                         LBLCHECK_CAP_COVARIANCE | LBLCHECK_CAP_NO_DEPTH | LBLCHECK_CAP_FLAGS;
    table.max_beacons = LBLCHECK_MAX_BEACONS;
    return table;
  }();
  return &kTable;
}
