// A sweep with one-way ranging: with perfect clocks every cell's ping is the
// two-way one, bit for bit; a vehicle clock 0.2 ms ahead lengthens every
// range by 0.307 m, which builtin:reference, a least-squares solver, turns into
// exactly the oracle's error (zero at the centre by symmetry); a moving
// vehicle is refused, as the oracle's motion model is two-way.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "replies/reply_source_factory.h"
#include "scenarios/scenario.h"
#include "sweep/cell_ping.h"
#include "sweep/sweep_runner.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {
namespace {

Scenario one_way(const ClockError& vehicle_clock) {
  Scenario s = load_scenario("paper");
  s.ranging.one_way = true;
  s.ranging.vehicle_clock = vehicle_clock;
  return s;
}

SweepOptions coarse() {
  SweepOptions o;
  o.area = std::array<double, 4>{10, 10, 90, 90};
  o.spacing_m = 20.0;
  o.refine_levels = 0;
  o.threads = 2;
  return o;
}

SweepResult sweep(const Scenario& s, const SweepOptions& o) {
  const ClientFactory factory = [] { return open_estimator("builtin:reference", {}); };
  return run_sweep(s, o, factory, "builtin:reference", {});
}

TEST(SweepOneWay, PerfectClocksGiveTheTwoWayPingsBitForBit) {
  const Scenario two = load_scenario("paper");
  const Scenario one = one_way(ClockError{});
  const auto source = make_reply_source("image", two, 0.005);
  SweepOptions o = coarse();
  o.tolerance.noise_sigma_s = 1e-5;
  o.ping_time_s = 86400.0;
  for (const Vec3& p : {Vec3(50, 50, 10), Vec3(3, 97, 10), Vec3(61, 12, 10)}) {
    const CellPing a = make_cell_ping(*source, ping_settings_for(two, o), p);
    const CellPing b = make_cell_ping(*source, ping_settings_for(one, o), p);
    EXPECT_EQ(a.ping.twtt_s, b.ping.twtt_s);
    EXPECT_EQ(a.labels, b.labels);
  }
}

TEST(SweepOneWay, AVehicleClockAheadIsTheLeastSquaresErrorOfLongRanges) {
  const SweepResult r = sweep(one_way(ClockError{2e-4, 0.0, 0.0}), coarse());
  ASSERT_FALSE(r.cells.empty());
  double largest_m = 0.0;
  for (const CellResult& cell : r.cells) {
    ASSERT_TRUE(std::isfinite(cell.err_m)) << cell.x_m << "," << cell.y_m;
    EXPECT_NEAR(cell.err_m, cell.oracle_err_m, 1e-6) << cell.x_m << "," << cell.y_m;
    if (cell.x_m == 50.0 && cell.y_m == 50.0) EXPECT_LT(cell.err_m, 1e-6);
    largest_m = std::max(largest_m, cell.err_m);
  }
  EXPECT_GT(largest_m, 0.02) << "a common range error moves off-centre fixes";
}

TEST(SweepOneWay, AMovingVehicleIsRefusedByName) {
  SweepOptions o = coarse();
  o.velocity_end_mps = Vec3(1.5, 0.0, 0.0);
  try {
    sweep(one_way(ClockError{}), o);
    FAIL() << "a moving one-way sweep ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--velocity-mps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lblcheck::sweep
