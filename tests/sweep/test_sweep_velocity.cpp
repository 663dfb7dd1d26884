// A sweep of a moving vehicle: builtin:reference, which ignores the motion,
// is off by the error the motion makes, computed here independently (first
// order in v / c through the geometry, no solver), while the oracle told the
// velocity recovers the truth; at rest nothing changes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "scenarios/scenario.h"
#include "sweep/sweep_runner.h"
#include "tests/support/paper_scenario.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {
namespace {

using test_support::paper;

SweepResult sweep_at(const Vec3& velocity_end_mps) {
  SweepOptions o;
  o.area = std::array<double, 4>{10, 10, 90, 90};
  o.spacing_m = 20.0;
  o.refine_levels = 0;
  o.threads = 2;
  o.velocity_end_mps = velocity_end_mps;
  const ClientFactory factory = [] { return open_estimator("builtin:reference", {}); };
  return run_sweep(paper(), o, factory, "builtin:reference", {});
}

// To first order the back leg is longer than the out leg by (v . u) (2 tau
// + d) / c, u the unit vector from the beacon to the vehicle: each range
// reads (v . u)(tau + d / 2) long, and a static least-squares solve at known
// depth moves the fix by (H^T H)^-1 H^T dr, H the horizontal directions.
double first_order_error_m(const Vec3& truth, const Vec3& v) {
  const Scenario& s = paper();
  const double c = 1535.0, d = s.turnaround_s;
  Eigen::MatrixXd h(static_cast<Eigen::Index>(s.beacons.size()), 2);
  Eigen::VectorXd dr(h.rows());
  for (Eigen::Index i = 0; i < h.rows(); ++i) {
    const Vec3 los = truth - s.beacons[static_cast<size_t>(i)].pos_end_m;
    const double tau = los.norm() / c;
    const Vec3 u = los.normalized();
    h.row(i) = los.head<2>().transpose() / los.norm();
    dr(i) = v.dot(u) * (tau + 0.5 * d);
  }
  const Eigen::Vector2d dp = (h.transpose() * h).ldlt().solve(h.transpose() * dr);
  return dp.norm();
}

TEST(SweepVelocity, ReferenceIgnoringMotionShowsTheExpectedErrorAt1p5) {
  const Vec3 v(1.5, 0.0, 0.0);
  const SweepResult r = sweep_at(v);
  ASSERT_FALSE(r.cells.empty());
  double largest_m = 0.0;
  for (const CellResult& cell : r.cells) {
    const Vec3 truth(cell.x_m, cell.y_m, paper().grid.depth_m);
    const double expected_m = first_order_error_m(truth, v);
    ASSERT_TRUE(std::isfinite(cell.err_m)) << cell.x_m << "," << cell.y_m;
    // Second-order terms: (v / c) and the curvature of the range circles, sub-mm here.
    EXPECT_NEAR(cell.err_m, expected_m, 5e-4 + 0.01 * expected_m)
        << "cell " << cell.x_m << "," << cell.y_m;
    EXPECT_LT(cell.oracle_err_m, 1e-6) << "the oracle is told the velocity";
    largest_m = std::max(largest_m, cell.err_m);
  }
  // Tens of millimetres: beyond the 1 cm a sweep judges, so the map shows it.
  EXPECT_GT(largest_m, 0.02);
  size_t wrong = 0;
  for (const CellResult& cell : r.cells) wrong += cell.verdict == Verdict::kWrongFix;
  EXPECT_GT(wrong, 0u);
}

TEST(SweepVelocity, AtRestTheStaticSweep) {
  const SweepResult still = sweep_at(Vec3::Zero());
  for (const CellResult& cell : still.cells) {
    EXPECT_LT(cell.err_m, 1e-6);
    EXPECT_EQ(cell.verdict, Verdict::kPass);
  }
}

}  // namespace
}  // namespace lblcheck::sweep
