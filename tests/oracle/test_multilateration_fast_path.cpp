// The oracle's fast path (ceres::TinySolver for every start, the covariance
// computed from the Jacobian as ceres::Covariance does) gives the answers of
// the reference path (a ceres::Problem, ceres::Solve and ceres::Covariance,
// the same multi-start search): the same global minimum and mirror, the same
// statuses, class and message, and diagnostics, covariance and residuals
// equal to the rounding, on random cases of every kind and on hand-picked
// places of the paper's square.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "oracle/internal/multilateration_detail.h"
#include "oracle/multilateration.h"
#include "tests/oracle/oracle_cases.h"
#include "tests/oracle/test_multilateration_util.h"

namespace lblcheck {
namespace {

using mlat::LocalSolver;

#ifdef LBLCHECK_SANITIZED_BUILD
constexpr int kCasesPerKind = 15;
#else
constexpr int kCasesPerKind = 150;
#endif

// Two solutions are one minimum when their costs agree to the cost's
// resolution (ceres::Solve stops at a relative cost change of 1e-13; with a
// large residual, a late reply, that is up to microns short of the minimum)
// and no barrier rises between them; the fast solution never costs more.
constexpr double kCostResolutionRel = 1e-12;
// The rounding of the cost itself (a sum of a few squares).
constexpr double kCostRoundingRel = 1e-13;
// ... and beyond that, lie within this fraction of the layout's scale.
constexpr double kSameMinimumRel = 1e-6;
// The floor of lengths compared: this fraction of the scale (at least 1 m).
constexpr double kLengthRel = 1e-9;
// Diagnostics and covariance agree to this relative size, beyond what the
// positions' difference moves them by.
constexpr double kValueRel = 1e-9;

// The ping as the oracle sees it, to evaluate costs and diagnostics at any point.
struct Setting {
  Setting(const LblConfig& c, const Ping& p, const OracleOptions& o)
      : config(c), ping(p), options(o) {
    // (Invalid pings never get this far: neither fix is usable.)
    if (!mlat::prepare_problem(config, ping, options, problem))
      geometry = mlat::analyse_geometry(problem, options.degenerate_tolerance);
  }
  double cost_m2(const Vec3& pos_end_m) const {
    return least_squares_cost_m2(config, ping, pos_end_m);
  }
  Vec3 centred(const Vec3& pos_end_m) const { return pos_end_m - problem.origin_end_m; }
  double floor_m() const { return kLengthRel * problem.scale_m; }
  double resolution_m2(double cost_m2) const {
    return kCostResolutionRel * cost_m2 + floor_m() * floor_m();
  }
  // Distance to the nearest replying beacon and, for a mirror-symmetric
  // layout, to the beacons' line/plane (where line-of-sight quantities turn).
  double turning_m(const Vec3& pos_end_m) const {
    double out = std::numeric_limits<double>::infinity();
    for (const Vec3& b : problem.beacons_c_m) out = std::min(out, (centred(pos_end_m) - b).norm());
    if (geometry.rank == problem.dims - 1)
      out = std::min(out, std::abs(geometry.weakest_direction().dot(centred(pos_end_m))));
    return out;
  }

  const LblConfig& config;
  const Ping& ping;
  const OracleOptions& options;
  mlat::CentredProblem problem;
  mlat::BeaconGeometry geometry;
};

// Both infinite alike, or within rel of the larger plus abs.
bool near(double a, double b, double rel, double abs = 0.0) {
  if (a == b) return true;
  if (std::isinf(a) || std::isinf(b)) return false;
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs;
}

::testing::AssertionResult same_minimum(const Setting& s, const Vec3& fast_end_m,
                                        const Vec3& ref_end_m, const char* what) {
  const double fast_m2 = s.cost_m2(fast_end_m), ref_m2 = s.cost_m2(ref_end_m);
  const double resolution_m2 = s.resolution_m2(ref_m2);
  const double apart_m = (fast_end_m - ref_end_m).norm();
  std::ostringstream why;
  if (!(fast_m2 <= ref_m2 + resolution_m2 && ref_m2 <= fast_m2 + resolution_m2))
    why << what << " costs " << fast_m2 << " vs " << ref_m2 << " m^2; ";
  if (!(apart_m <= kSameMinimumRel * s.problem.scale_m))
    why << what << " " << apart_m << " m apart; ";
  for (int k = 1; k < 16 && apart_m > s.floor_m(); ++k) {
    const double between_m2 = s.cost_m2(ref_end_m + (fast_end_m - ref_end_m) * (k / 16.0));
    if (!(between_m2 <= std::max(fast_m2, ref_m2) + resolution_m2)) {
      why << what << ": a barrier of " << between_m2 - std::max(fast_m2, ref_m2)
          << " m^2 between; ";
      break;
    }
  }
  if (why.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << why.str();
}

std::string without_hdop(const std::string& message) {
  static const std::regex hdop("HDOP [^;,]*");
  return std::regex_replace(message, hdop, "HDOP");
}

// The minimum a solution stands for: Newton's method with the exact Hessian
// from it (the point itself where the Hessian is not positive definite).
Vec3 minimum_near(const Setting& s, const Vec3& pos_end_m) {
  Vec3 pos_c_m = s.centred(pos_end_m);
  if (!mlat::newton_polish(s.problem, pos_c_m)) return pos_end_m;
  return pos_c_m + s.problem.origin_end_m;
}

// Reference fixes that are AMBIGUOUS only because ceres::Solve stopped one
// start short of the minimum in a curved valley (a tenth of a millimetre,
// over the "distinct" limit) and counted that point as a second minimum:
// Newton's method from it lands on the fix's minimum. The fast path, which
// finishes every start at the minimum itself, does not see two.
int g_spurious_second_minima = 0;

bool spurious_second_minimum(const Setting& s, const OracleFix& fast, const OracleFix& ref) {
  if (!ref.mirror_pos_end_m || fast.mirror_pos_end_m || s.geometry.rank == s.problem.dims - 1)
    return false;
  const Vec3 second_end_m = minimum_near(s, *ref.mirror_pos_end_m);
  return (second_end_m - minimum_near(s, ref.pos_end_m)).norm() <=
             kSameMinimumRel * s.problem.scale_m &&
         (second_end_m - fast.pos_end_m).norm() <= kSameMinimumRel * s.problem.scale_m;
}

::testing::AssertionResult same_answers(const Setting& s, const OracleFix& fast, OracleFix ref) {
  std::ostringstream why;
  if (spurious_second_minimum(s, fast, ref)) {
    ++g_spurious_second_minima;
    // What the reference would say of its one minimum.
    ref.mirror_pos_end_m.reset();
    ref.geometry = fast.geometry;
    ref.message = fast.message;
    if (fast.geometry == GeometryClass::kAmbiguous) why << "fast fix AMBIGUOUS; ";
  }
  if (fast.termination != ref.termination) why << "termination; ";
  if (fast.usable != ref.usable) why << "usable; ";
  if (fast.geometry != ref.geometry)
    why << "geometry " << to_string(fast.geometry) << " vs " << to_string(ref.geometry) << "; ";
  // (HDOP is compared as a number below; in the message it is rounded.)
  if (without_hdop(fast.message) != without_hdop(ref.message))
    why << "message '" << fast.message << "'; ";
  if (fast.beacons_used != ref.beacons_used) why << "beacons_used; ";
  if (fast.replies_used != ref.replies_used || fast.dof != ref.dof ||
      fast.solved_dims != ref.solved_dims || fast.residuals_m.size() != ref.residuals_m.size())
    why << "counts; ";
  if (fast.mirror_pos_end_m.has_value() != ref.mirror_pos_end_m.has_value())
    why << "mirror reported by one only; ";
  if (!why.str().empty())
    return ::testing::AssertionFailure() << why.str() << "(reference: " << ref.message << ")";
  if (!fast.usable) return ::testing::AssertionSuccess();
  // An exact tie of two minima (a layout symmetric about the vehicle) may
  // come out in either order: then the pair is compared.
  Vec3 ref_pos_end_m = ref.pos_end_m;
  std::optional<Vec3> ref_mirror_end_m = ref.mirror_pos_end_m;
  if (ref_mirror_end_m &&
      (fast.pos_end_m - ref.pos_end_m).norm() > (fast.pos_end_m - *ref_mirror_end_m).norm()) {
    const double a_m2 = s.cost_m2(ref.pos_end_m), b_m2 = s.cost_m2(*ref_mirror_end_m);
    if (!(std::abs(a_m2 - b_m2) <= s.resolution_m2(a_m2)))
      why << "the fix is the reference's mirror (costs " << b_m2 << " vs " << a_m2 << "); ";
    std::swap(ref_pos_end_m, *ref_mirror_end_m);
  }
  if (auto r = same_minimum(s, fast.pos_end_m, ref_pos_end_m, "fix"); !r) why << r.message();
  if (fast.mirror_pos_end_m) {
    if (auto r = same_minimum(s, *fast.mirror_pos_end_m, *ref_mirror_end_m, "mirror"); !r)
      why << r.message();
  }
  // What follows moves with the position: residuals by at most the
  // distance, line-of-sight quantities by the distance over the distance
  // to where they turn (a beacon; the plane of a mirror-symmetric layout).
  const double apart_m = (fast.pos_end_m - ref_pos_end_m).norm();
  // (H^T H)^-1 moves by its condition number (at most n GDOP^2) times that.
  const double condition = static_cast<double>(ref.replies_used) * ref.gdop * ref.gdop;
  double moved_rel =
      kValueRel + (apart_m > 0.0 ? 4.0 * condition * apart_m / s.turning_m(ref_pos_end_m) : 0.0);
  // (Singular at the fix: only where the infinities are is compared.)
  if (!std::isfinite(moved_rel)) moved_rel = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < fast.residuals_m.size(); ++i)
    if (!near(fast.residuals_m[i], ref.residuals_m[i], 0.0, apart_m + 2.0 * s.floor_m()))
      why << "residual " << i << " " << fast.residuals_m[i] << " vs " << ref.residuals_m[i] << "; ";
  if (!near(fast.cost_m2, ref.cost_m2, 0.0, s.resolution_m2(ref.cost_m2)) ||
      !(fast.cost_m2 <= ref.cost_m2 * (1.0 + kCostRoundingRel) + s.floor_m() * s.floor_m()))
    why << "cost " << fast.cost_m2 << " vs " << ref.cost_m2 << " (" << fast.cost_m2 - ref.cost_m2
        << "); ";
  const double sigma2 = fast.range_sigma_m * fast.range_sigma_m;
  if (!near(fast.chi2, ref.chi2, 0.0, s.resolution_m2(ref.cost_m2) / sigma2)) why << "chi2; ";
  const double dops[][2] = {{fast.hdop, ref.hdop},
                            {fast.vdop, ref.vdop},
                            {fast.gdop, ref.gdop},
                            {fast.crb_horizontal_m, ref.crb_horizontal_m},
                            {fast.crb_position_m, ref.crb_position_m}};
  for (const auto& d : dops)
    if (!near(d[0], d[1], moved_rel)) why << "DOP/CRB " << d[0] << " vs " << d[1] << "; ";
  double largest_m2 = 0.0;
  for (int k = 0; k < 9; ++k)
    if (std::isfinite(ref.covariance_m2(k)))
      largest_m2 = std::max(largest_m2, std::abs(ref.covariance_m2(k)));
  const double covariance_tol_m2 = std::isinf(moved_rel) ? moved_rel : moved_rel * largest_m2;
  for (int k = 0; k < 9; ++k)
    if (!near(fast.covariance_m2(k), ref.covariance_m2(k), 0.0, covariance_tol_m2))
      why << "covariance[" << k << "] " << fast.covariance_m2(k) << " vs " << ref.covariance_m2(k)
          << "; ";
  // At one point (up to the rounding of the fix's END coordinates) the
  // covariance is ceres::Covariance's to the rounding.
  const double end_rounding_m =
      4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, s.problem.origin_end_m.norm());
  const double at_point_rel =
      kValueRel + 4.0 * condition * end_rounding_m / s.turning_m(fast.pos_end_m);
  if (s.options.covariance == CovarianceSource::kCeres &&
      !mlat::dilution_of_precision(s.problem, s.centred(fast.pos_end_m)).singular) {
    mlat::RangeSolver reference(s.problem, s.options, LocalSolver::kCeresProblem);
    const auto at_fast = reference.covariance_m2(s.centred(fast.pos_end_m));
    if (!at_fast) {
      why << "ceres::Covariance fails at the fast fix; ";
    } else {
      for (int k = 0; k < 9; ++k)
        if (!near(fast.covariance_m2(k), (*at_fast)(k), 0.0, at_point_rel * largest_m2))
          why << "covariance[" << k << "] " << fast.covariance_m2(k) << " vs ceres::Covariance's "
              << (*at_fast)(k) << " (" << fast.covariance_m2(k) / (*at_fast)(k)-1.0 << "); ";
    }
  }
  if (why.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << why.str() << "(reference: " << ref.message << ")";
}

// The fast and the reference solve of one ping, under each covariance source.
::testing::AssertionResult fast_is_reference(const LblConfig& config, const Ping& ping,
                                             OracleOptions options = {}) {
  for (CovarianceSource source : {CovarianceSource::kCeres, CovarianceSource::kAnalytic}) {
    options.covariance = source;
    const OracleFix fast = mlat::solve_static_fix(config, ping, options, LocalSolver::kTinySolver);
    const OracleFix ref = mlat::solve_static_fix(config, ping, options, LocalSolver::kCeresProblem);
    auto result = same_answers(Setting(config, ping, options), fast, ref);
    if (!result) return result << " [covariance " << to_string(source) << "]";
  }
  return ::testing::AssertionSuccess();
}

class MultilaterationFastPath : public ::testing::TestWithParam<int> {};

TEST_P(MultilaterationFastPath, SameAnswersAsTheReferenceOnRandomCases) {
  const int kind = GetParam();
  // LBLCHECK_FAST_PATH_CASES=N explores more cases by hand.
  const char* more = std::getenv("LBLCHECK_FAST_PATH_CASES");
  const int cases = more ? std::atoi(more) : kCasesPerKind;
  const int spurious_before = g_spurious_second_minima;
  for (bool with_depth : {true, false}) {
    std::mt19937_64 rng(20261225 + 37 * kind + (with_depth ? 5 : 0));
    int failures = 0;
    for (int i = 0; i < cases; ++i) {
      const oracle_cases::Case c = oracle_cases::make_case(kind, with_depth, rng);
      OracleOptions options;
      options.timing_sigma_s = oracle_cases::kTimingSigmaS;
      const auto result = fast_is_reference(c.config, c.ping, options);
      EXPECT_TRUE(result) << "case " << i << ": " << c.what << oracle_cases::as_code(c);
      if (!result && ++failures >= 10) break;
    }
  }
  const int spurious = g_spurious_second_minima - spurious_before;
  std::printf("kind %d: %d of %d reference fixes AMBIGUOUS by a spurious second minimum\n", kind,
              spurious, 2 * cases);
  EXPECT_LE(spurious, 2 * cases / 20);
}

INSTANTIATE_TEST_SUITE_P(Kinds, MultilaterationFastPath, ::testing::Range(0, oracle_cases::kKinds));

using mlat_test::paper_square;

Ping ping_at(const LblConfig& config, const Vec3& truth, bool with_depth, double sigma_s,
             std::mt19937_64& rng) {
  return mlat_test::ping_from(config, truth, with_depth, sigma_s, sigma_s > 0.0 ? &rng : nullptr);
}

struct Place {
  const char* what;
  Vec3 truth_m;
};

// Hand-picked places: near a beacon, on a baseline, the centre, below and
// on the beacons' plane, far outside; each exact and noisy, with and without
// depth, with all replies and with one reply 20 ms late.
TEST(MultilaterationFastPath, SameAnswersAtHandPickedPlacesOfThePaperSquare) {
  const std::vector<Place> places = {
      {"near beacon B1", {0.3, 0.2, 10.5}},    {"1 cm from beacon B3", {100, 99.99, 10}},
      {"on baseline B1-B2", {40, 0, 10}},      {"on baseline B2-B3", {100, 63, 12}},
      {"centre of the square", {50, 50, 10}},  {"centre, below the plane", {50, 50, 60}},
      {"below the plane", {20, 70, 40}},       {"on the plane", {30, 60, 10}},
      {"just off the plane", {30, 60, 10.01}}, {"far outside", {900, -400, 30}},
      {"above the beacons", {70, 20, 2}},      {"on the diagonal", {25, 25, 10}},
  };
  std::mt19937_64 rng(19);
  for (const LblConfig& config : {paper_square(), mlat_test::tilted_array()}) {
    for (const Place& place : places) {
      for (bool with_depth : {true, false}) {
        for (double sigma_s : {0.0, 1e-5}) {
          for (int late = -1; late < 4; ++late) {
            Ping ping = ping_at(config, place.truth_m, with_depth, sigma_s, rng);
            if (late >= 0) ping.twtt_s[late] += 0.02;
            EXPECT_TRUE(fast_is_reference(config, ping))
                << place.what << (with_depth ? ", depth" : ", no depth") << ", sigma " << sigma_s
                << " s, late reply " << late << ", beacon 0 at z "
                << config.beacons[0].pos_end_m.z();
          }
        }
      }
    }
  }
}

// Degenerate layouts: three collinear beacons, two replies, three replies
// without depth; and the options that change the path: a prior, a robust
// loss (which keeps ceres::Solve: bit-identical), a UTM-sized offset.
TEST(MultilaterationFastPath, SameAnswersOnDegenerateLayoutsAndOptions) {
  std::mt19937_64 rng(23);
  LblConfig line = paper_square();
  line.beacons = {{"B1", {0, 0, 10}}, {"B2", {50, 0, 12}}, {"B3", {100, 0, 9}}};
  for (const Vec3& truth : {Vec3(30, 40, 20), Vec3(60, 0.5, 15), Vec3(-80, 10, 30)}) {
    for (double sigma_s : {0.0, 1e-5}) {
      EXPECT_TRUE(fast_is_reference(line, ping_at(line, truth, true, sigma_s, rng)))
          << "collinear at known depth " << truth.transpose();
      Ping two = ping_at(line, truth, true, sigma_s, rng);
      two.twtt_s[1] = std::numeric_limits<double>::quiet_NaN();
      EXPECT_TRUE(fast_is_reference(line, two)) << "two replies " << truth.transpose();
    }
  }
  const LblConfig square = paper_square();
  for (const Vec3& truth : {Vec3(30, 40, 20), Vec3(80, 90, 10), Vec3(10, 20, 80)}) {
    Ping three = ping_at(square, truth, false, 1e-5, rng);
    three.twtt_s[2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(fast_is_reference(square, three)) << "three replies, no depth";
    Ping prior = ping_at(square, truth, false, 1e-5, rng);
    prior.prior_pos_end_m = Vec3(truth.x(), truth.y(), 20.0 - truth.z());  // nearer the mirror
    EXPECT_TRUE(fast_is_reference(square, prior)) << "prior " << truth.transpose();
    for (RobustLoss loss : {RobustLoss::kHuber, RobustLoss::kCauchy}) {
      OracleOptions robust;
      robust.loss = loss;
      Ping late = ping_at(square, truth, true, 1e-5, rng);
      late.twtt_s[0] += 0.02;
      const OracleFix fast = mlat::solve_static_fix(square, late, robust, LocalSolver::kTinySolver);
      const OracleFix ref =
          mlat::solve_static_fix(square, late, robust, LocalSolver::kCeresProblem);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(fast.pos_end_m[k], ref.pos_end_m[k]) << to_string(loss);
      for (int k = 0; k < 9; ++k) EXPECT_EQ(fast.covariance_m2(k), ref.covariance_m2(k));
    }
  }
  LblConfig utm = paper_square();
  for (Beacon& b : utm.beacons) b.pos_end_m += Vec3(512345.25, 5123456.5, 0.0);
  for (bool with_depth : {true, false}) {
    const Ping ping = ping_at(utm, Vec3(512395.0, 5123500.0, 25.0), with_depth, 1e-5, rng);
    EXPECT_TRUE(fast_is_reference(utm, ping)) << "UTM offset";
  }
}

}  // namespace
}  // namespace lblcheck
