// A hand-picked case where the oracle used to stop in a local minimum: four
// beacons of a 100 m array (500 km from the origin), known depth, one reply
// late by about 35 ms of round trip. The closed-form start leads to a minimum
// costing 983.14 m^2; the global one, 16.7 m away, costs 979.73 m^2. Uses only
// solve_fix and the test's own cost, so it runs against any oracle version.
#include <gtest/gtest.h>

#include <cmath>

#include "oracle/multilateration.h"
#include "tests/oracle/dense_least_squares.h"

namespace lblcheck {
namespace {

TEST(MultilaterationLocalMinimum, FourBeaconsOneLateReplyGetTheLowerOfTwoMinima) {
  LblConfig config;
  config.sound_speed_mps = 1500.0;
  config.turnaround_s = 0.01;
  config.beacons = {{"B0", {317818.37518902181, 5749324.9090991393, 8.770903479876754}},
                    {"B1", {317797.81934256083, 5749294.0010543671, 3.5516623940724017}},
                    {"B2", {317783.28102398955, 5749335.1623544488, 9.1384755557766546}},
                    {"B3", {317735.62054526946, 5749254.9752952717, 1.0512214126208979}}};
  Ping ping;
  ping.twtt_s = {0.1455092518871749, 0.049352610389346845, 0.086225558283469408,
                 0.069556858622369627};
  ping.depth_m = 7.5341146934431533;
  OracleOptions options;
  options.timing_sigma_s = 1e-5;
  const OracleFix fix = solve_fix(config, ping, options);
  EXPECT_TRUE(fix.usable) << fix.message;
  const dense_ls::DenseMinimum dense = dense_ls::dense_minimum(config, ping, fix.pos_end_m, 400);
  EXPECT_NEAR(dense.cost_m2, 979.7258, 1e-3);  // the global minimum (the local one: 983.14)
  const double cost_m2 = dense_ls::cost_m2(config, ping, fix.pos_end_m);
  EXPECT_LE(cost_m2, dense.cost_m2 * (1.0 + 1e-6) + 1e-9)
      << "oracle fix " << (fix.pos_end_m - config.beacons[0].pos_end_m).transpose()
      << " (from B0), the minimum " << (dense.pos_end_m - config.beacons[0].pos_end_m).transpose();
  EXPECT_LE((fix.pos_end_m - dense.pos_end_m).norm(), 1e-3);
  // The search (leave-one-out, reflections, grid) is as deterministic as one start.
  const OracleFix again = solve_fix(config, ping, options);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(again.pos_end_m[k], fix.pos_end_m[k]);
  EXPECT_EQ(again.iterations, fix.iterations);
  EXPECT_EQ(again.geometry, fix.geometry);
}

}  // namespace
}  // namespace lblcheck
