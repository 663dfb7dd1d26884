// The oracle's fix is the GLOBAL least-squares minimum: on hundreds of random
// cases (3-8 beacons, one late reply, thin and exactly collinear layouts,
// vehicles near a beacon or on a baseline, UTM-sized offsets, with and
// without depth) its cost is never above a dense brute-force search's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include "core/straight_line_times.h"
#include "oracle/multilateration.h"
#include "tests/oracle/dense_least_squares.h"

namespace lblcheck {
namespace {

constexpr double kSoundSpeedMps = 1500.0;
constexpr double kTimingSigmaS = 1e-5;
// Fewer cases under the sanitizers (about 20x slower): the same generators.
#ifdef LBLCHECK_SANITIZED_BUILD
constexpr int kCasesPerKind = 12;
#else
constexpr int kCasesPerKind = 60;
#endif

struct Case {
  std::string what;
  LblConfig config;
  Ping ping;
  Vec3 truth_m = Vec3::Zero();
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Replies from truth with timing noise; one reply (chosen by the caller) late.
Ping ping_from(const LblConfig& config, const Vec3& truth, bool with_depth, std::mt19937_64& rng,
               int late_index = -1, double late_one_way_s = 0.0) {
  std::normal_distribution<double> noise(0.0, kTimingSigmaS);
  Ping ping;
  ping.twtt_s = straight_line_one_way_s(config, truth);
  for (size_t i = 0; i < ping.twtt_s.size(); ++i) {
    double one_way_s = ping.twtt_s[i] + noise(rng);
    if (static_cast<int>(i) == late_index) one_way_s += late_one_way_s;
    ping.twtt_s[i] = round_trip_s(one_way_s, config.turnaround_s);
  }
  if (with_depth) ping.depth_m = truth.z();
  return ping;
}

LblConfig config_of(const std::vector<Vec3>& beacons, const Vec3& offset_m) {
  LblConfig config;
  config.sound_speed_mps = kSoundSpeedMps;
  config.turnaround_s = 0.01;
  for (size_t i = 0; i < beacons.size(); ++i) {
    std::string id = "B";  // by append: GCC 12 warns falsely on "B" + std::to_string(i)
    id += std::to_string(i);
    config.beacons.push_back({id, beacons[i] + offset_m});
  }
  return config;
}

// Beacons in a 1 km square at 0-100 m depth; half the cases 500 km from the origin.
std::vector<Vec3> random_layout(std::mt19937_64& rng, int n) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i)
    out.emplace_back(uniform(rng, -500, 500), uniform(rng, -500, 500), uniform(rng, 0, 100));
  return out;
}

// Beacons along a random horizontal line, off it by up to `thickness` of its length.
std::vector<Vec3> line_layout(std::mt19937_64& rng, int n, double thickness, Vec3* dir_out) {
  const double heading = uniform(rng, -M_PI, M_PI);
  const Vec3 dir(std::cos(heading), std::sin(heading), 0.0), side(-dir.y(), dir.x(), 0.0);
  const double length_m = uniform(rng, 200, 1500);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double along = length_m * (n == 1 ? 0.0 : double(i) / (n - 1) - 0.5);
    const double off = thickness * length_m * uniform(rng, -1, 1);
    out.push_back(dir * along + side * off + Vec3(0, 0, uniform(rng, 0, 100)));
  }
  if (dir_out) *dir_out = dir;
  return out;
}

Vec3 random_vehicle(std::mt19937_64& rng, double half_width_m) {
  return Vec3(uniform(rng, -half_width_m, half_width_m), uniform(rng, -half_width_m, half_width_m),
              uniform(rng, 0, 100));
}

Vec3 maybe_utm(std::mt19937_64& rng) {
  return uniform(rng, 0, 1) < 0.5 ? Vec3(uniform(rng, 3e5, 7e5), uniform(rng, 4e6, 6e6), 0.0)
                                  : Vec3::Zero();
}

// One of the case kinds, drawn from rng.
Case make_case(int kind, bool with_depth, std::mt19937_64& rng) {
  Case c;
  const Vec3 offset = maybe_utm(rng);
  const int n = std::uniform_int_distribution<int>(3, 8)(rng);
  std::vector<Vec3> beacons;
  Vec3 truth = random_vehicle(rng, 700);
  int late = -1;
  double late_s = 0.0;
  Vec3 dir = Vec3::UnitX();
  switch (kind) {
    case 0:
      c.what = "random layout";
      beacons = random_layout(rng, n);
      break;
    case 1:
      c.what = "random layout, one late reply";
      beacons = random_layout(rng, n);
      late = std::uniform_int_distribution<int>(0, n - 1)(rng);
      late_s = uniform(rng, 2e-3, 50e-3);
      break;
    case 2:
      c.what = "thin layout, one late reply";
      beacons = line_layout(rng, n, uniform(rng, 0.002, 0.04), &dir);
      late = std::uniform_int_distribution<int>(0, n - 1)(rng);
      late_s = uniform(rng, 2e-3, 50e-3);
      break;
    case 3:
      c.what = "thin layout";
      beacons = line_layout(rng, n, uniform(rng, 0.002, 0.04), &dir);
      break;
    case 4:
      c.what = "exactly collinear layout";
      beacons = line_layout(rng, n, 0.0, &dir);
      if (uniform(rng, 0, 1) < 0.5) {
        late = std::uniform_int_distribution<int>(0, n - 1)(rng);
        late_s = uniform(rng, 2e-3, 50e-3);
      }
      break;
    case 5: {
      c.what = "vehicle near a beacon";
      beacons = random_layout(rng, n);
      const Vec3& b = beacons[std::uniform_int_distribution<int>(0, n - 1)(rng)];
      truth = b + Vec3(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
      truth.z() = std::max(truth.z(), 0.5);
      if (uniform(rng, 0, 1) < 0.5) {
        late = std::uniform_int_distribution<int>(0, n - 1)(rng);
        late_s = uniform(rng, 2e-3, 50e-3);
      }
      break;
    }
    case 7:
      // Paper-sized arrays: a late reply moves the fit by much of the array.
      c.what = "100 m layout, one late reply";
      beacons = random_layout(rng, n);
      for (Vec3& b : beacons) b = Vec3(b.x() / 8, b.y() / 8, b.z() / 4);
      truth = random_vehicle(rng, 90);
      late = std::uniform_int_distribution<int>(0, n - 1)(rng);
      late_s = uniform(rng, 2e-3, 50e-3);
      break;
    default: {
      c.what = "vehicle on a baseline";
      beacons = uniform(rng, 0, 1) < 0.5 ? random_layout(rng, n)
                                         : line_layout(rng, n, uniform(rng, 0.0, 0.03), &dir);
      const Vec3& a = beacons[0];
      const Vec3& b = beacons[1];
      truth = a + (b - a) * uniform(rng, 0, 1);
      if (uniform(rng, 0, 1) < 0.5) {
        late = std::uniform_int_distribution<int>(0, n - 1)(rng);
        late_s = uniform(rng, 2e-3, 50e-3);
      }
      break;
    }
  }
  if (!with_depth && (kind == 4 || kind == 2 || kind == 3)) {
    // Without depth a line layout is a circle of solutions: give it height.
    for (Vec3& b : beacons) b.z() = uniform(rng, 0, 300);
  }
  c.config = config_of(beacons, offset);
  c.truth_m = truth + offset;
  c.ping = ping_from(c.config, c.truth_m, with_depth, rng, late, late_s);
  c.what += with_depth ? ", known depth" : ", no depth";
  if (late >= 0) c.what += ", reply " + std::to_string(late) + " late";
  return c;
}

// The case as C++ (to make a hand-picked test of it).
std::string as_code(const Case& c) {
  std::ostringstream out;
  out.precision(17);
  out << "\n  beacons {";
  for (const Beacon& b : c.config.beacons)
    out << "{" << b.pos_end_m.x() << ", " << b.pos_end_m.y() << ", " << b.pos_end_m.z() << "}, ";
  out << "}\n  twtt_s {";
  for (double t : c.ping.twtt_s) out << t << ", ";
  out << "}";
  if (c.ping.depth_m) out << "\n  depth_m " << *c.ping.depth_m;
  return out.str();
}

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
           << (dense.pos_end_m - c.config.beacons[0].pos_end_m).transpose() << as_code(c);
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
         << ")" << as_code(c);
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
      const Case c = make_case(kind, with_depth, rng);
      const auto result = oracle_is_global(c);
      EXPECT_TRUE(result) << "case " << i;
      if (!result && ++failures >= 20) break;
      if (kind == 4 && with_depth) expect_equal_mirror(c);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, MultilaterationGlobal, ::testing::Range(0, 8));

}  // namespace
}  // namespace lblcheck
