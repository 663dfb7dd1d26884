// The oracle's fix is the GLOBAL least-squares minimum: on hundreds of random
// cases (3-8 beacons, one late reply, thin and exactly collinear layouts,
// vehicles near a beacon or on a baseline, UTM-sized offsets, with and
// without depth) its cost is never above a dense brute-force search's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "oracle/multilateration.h"
#include "tests/oracle/dense_least_squares.h"
#include "tests/oracle/oracle_cases.h"

namespace lblcheck {
namespace {

using oracle_cases::Case;
using oracle_cases::kTimingSigmaS;

// Fewer cases under the sanitizers (about 20x slower): the same generators.
#ifdef LBLCHECK_SANITIZED_BUILD
constexpr int kCasesPerKind = 12;
#else
constexpr int kCasesPerKind = 60;
#endif

// The oracle's cost is the dense minimum's or lower; returns false (with a
// message) when not.
::testing::AssertionResult oracle_is_global(const Case& c) {
  OracleOptions options;
  options.timing_sigma_s = kTimingSigmaS;
  const OracleFix fix = solve_fix(c.config, c.ping, options);
  if (fix.geometry == GeometryClass::kInsufficient) return ::testing::AssertionSuccess();
  const int cells = fix.solved_dims == 2 ? 400 : 90;
  const dense_ls::DenseMinimum dense = dense_ls::dense_minimum(c.config, c.ping, c.truth_m, cells);
  if (!fix.usable)
    return ::testing::AssertionFailure()
           << c.what << ": " << fix.message << "; cost " << fix.cost_m2 << " at "
           << (fix.pos_end_m - c.config.beacons[0].pos_end_m).transpose() << ", dense minimum "
           << dense.cost_m2 << " at "
           << (dense.pos_end_m - c.config.beacons[0].pos_end_m).transpose()
           << oracle_cases::as_code(c);
  const double own_cost_m2 = dense_ls::cost_m2(c.config, c.ping, fix.pos_end_m);
  const double api_cost_m2 = least_squares_cost_m2(c.config, c.ping, fix.pos_end_m);
  if (!(std::abs(api_cost_m2 - own_cost_m2) <= 1e-9 * own_cost_m2 + 1e-12) ||
      !(std::abs(fix.cost_m2 - own_cost_m2) <= 1e-9 * own_cost_m2 + 1e-12))
    return ::testing::AssertionFailure()
           << c.what << ": costs disagree: fix.cost_m2 " << fix.cost_m2
           << ", least_squares_cost_m2 " << api_cost_m2 << ", test's " << own_cost_m2;
  if (fix.cost_m2 <= dense.cost_m2 * (1.0 + 1e-6) + 1e-9) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << c.what << ": oracle cost " << fix.cost_m2 << " m^2 at "
         << (fix.pos_end_m - c.config.beacons[0].pos_end_m).transpose() << ", dense minimum "
         << dense.cost_m2 << " m^2 at "
         << (dense.pos_end_m - c.config.beacons[0].pos_end_m).transpose() << " (" << fix.message
         << ")" << oracle_cases::as_code(c);
}

// Exactly collinear beacons at known depth: AMBIGUOUS, and both mirror
// solutions cost the same (the dense minimum, checked above, is either).
void expect_equal_mirror(const Case& c) {
  OracleOptions options;
  options.timing_sigma_s = kTimingSigmaS;
  const OracleFix fix = solve_fix(c.config, c.ping, options);
  if (fix.geometry == GeometryClass::kInsufficient) return;
  EXPECT_EQ(fix.geometry, GeometryClass::kAmbiguous) << c.what << ": " << fix.message;
  ASSERT_TRUE(fix.mirror_pos_end_m.has_value()) << c.what;
  const double mirror_m2 = dense_ls::cost_m2(c.config, c.ping, *fix.mirror_pos_end_m);
  EXPECT_NEAR(mirror_m2, fix.cost_m2, 1e-9 * fix.cost_m2 + 1e-9) << c.what;
}

class MultilaterationGlobal : public ::testing::TestWithParam<int> {};

TEST_P(MultilaterationGlobal, OracleCostIsTheDenseMinimum) {
  const int kind = GetParam();
  for (bool with_depth : {true, false}) {
    std::mt19937_64 rng(20261218 + 101 * kind + (with_depth ? 7 : 0));
    int failures = 0;
    // LBLCHECK_GLOBAL_CASES=N explores more cases by hand.
    const char* more = std::getenv("LBLCHECK_GLOBAL_CASES");
    const int cases = more ? std::atoi(more) : kCasesPerKind;
    for (int i = 0; i < cases; ++i) {
      const Case c = oracle_cases::make_case(kind, with_depth, rng);
      const auto result = oracle_is_global(c);
      EXPECT_TRUE(result) << "case " << i;
      if (!result && ++failures >= 20) break;
      if (kind == 4 && with_depth) expect_equal_mirror(c);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, MultilaterationGlobal, ::testing::Range(0, oracle_cases::kKinds));

}  // namespace
}  // namespace lblcheck
