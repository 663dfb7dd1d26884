// The adaptive fix deadline of out-of-process estimators in a sweep
// (docs/reliability.md, "Hangs"): a late fix is set aside and decided by the
// full fix deadline, so the verdicts are those of a sweep that waits for
// every fix, whatever the thread count; a correct but slow estimator with
// rare long stalls is never TIMEOUT; and the full deadline stays the cap.
// No timing is asserted: which fixes were set aside depends on the machine.
#include <gtest/gtest.h>

#include "lblcheck_test_plugins.h"
#include "scenarios/scenario.h"
#include "sweep/sweep_runner.h"
#include "tests/estimators/broken/slow_with_pauses.h"
#include "tests/support/paper_scenario.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {
namespace {

using test_support::paper;

// The estimator as a plain client: every fix waited for up to the full
// deadline (fix_or_set_aside() left to its default), as before the adaptive
// deadline existed.
class AlwaysWaits final : public EstimatorClient {
 public:
  explicit AlwaysWaits(std::unique_ptr<EstimatorClient> inner) : inner_(std::move(inner)) {}
  void configure(const LblConfig& config) override { inner_->configure(config); }
  void reset() override { inner_->reset(); }
  FixOutcome fix(const Ping& ping) override { return inner_->fix(ping); }
  std::string describe() const override { return inner_->describe(); }

 private:
  std::unique_ptr<EstimatorClient> inner_;
};

SweepResult sweep_of(const std::string& spec, SweepOptions o, int threads, double timeout_s,
                     bool always_wait = false) {
  EstimatorOptions eo;
  eo.fix_timeout_s = timeout_s;
  const ClientFactory factory = [spec, eo, always_wait]() -> std::unique_ptr<EstimatorClient> {
    if (always_wait) return std::make_unique<AlwaysWaits>(open_estimator(spec, eo));
    return open_estimator(spec, eo);
  };
  o.threads = threads;
  return run_sweep(paper(), o, factory, spec, {});
}

SweepOptions area(double x0, double y0, double x1, double y1, double spacing_m, int levels) {
  SweepOptions o;
  o.area = std::array<double, 4>{x0, y0, x1, y1};
  o.spacing_m = spacing_m;
  o.refine_levels = levels;
  return o;
}

void expect_same_cells(const SweepResult& a, const SweepResult& b, const char* what) {
  ASSERT_EQ(a.cells.size(), b.cells.size()) << what;
  for (size_t i = 0; i < a.cells.size(); ++i) {
    EXPECT_EQ(format_cell_record(a.cells[i]), format_cell_record(b.cells[i])) << what;
  }
}

bool in_hang_box(const CellResult& c) {  // tests/estimators/broken/hang_in_box.cpp
  return c.x_m >= 60.0 && c.x_m <= 64.0 && c.y_m >= 30.0 && c.y_m <= 34.0;
}

TEST(SweepLateFixes, HangRegionIsTheSameAsWithTheFullDeadlineForAnyThreadCount) {
  // 2 m cells around the box, refined once: the box's base cells are reached
  // after enough answered fixes for the adaptive deadline, and its children
  // (one level later) are all judged with it in force.
  const SweepOptions o = area(54, 24, 70, 40, 2, 1);
  const SweepResult waits = sweep_of(test_plugins::kHangInBox, o, 2, 0.25, true);
  const SweepResult one = sweep_of(test_plugins::kHangInBox, o, 1, 0.25);
  const SweepResult two = sweep_of(test_plugins::kHangInBox, o, 2, 0.25);
  ASSERT_TRUE(waits.complete && one.complete && two.complete);
  int timeouts = 0;
  for (const CellResult& c : waits.cells) {
    EXPECT_EQ(c.verdict == Verdict::kTimeout, in_hang_box(c)) << c.x_m << ", " << c.y_m;
    timeouts += c.verdict == Verdict::kTimeout ? 1 : 0;
  }
  EXPECT_EQ(timeouts, 4 + 4 * 8);  // 2 x 2 base cells, each split 3 x 3
  expect_same_cells(waits, one, "adaptive, 1 thread");
  expect_same_cells(waits, two, "adaptive, 2 threads");
}

int stalls_among(const SweepResult& r) {
  int n = 0;
  for (const CellResult& c : r.cells)
    n += test_plugins::pause_kind(c.x_m, c.y_m) == test_plugins::SlowPause::kStall ? 1 : 0;
  return n;
}

TEST(SweepLateFixes, SlowPluginWithRareStallsIsNeverTimeout) {
  // 1,600 cells of 2 ms fixes, a few 10x slower, a few stalled 100x: the
  // stalls are far beyond 20 x the usual p99 and sleep, so they are set
  // aside; the full 1 s deadline decides them, and they answered.
  const SweepOptions o = area(10, 10, 90, 90, 2, 0);
  const SweepResult one = sweep_of(test_plugins::kSlowWithPauses, o, 1, 1.0);
  const SweepResult two = sweep_of(test_plugins::kSlowWithPauses, o, 2, 1.0);
  ASSERT_TRUE(one.complete && two.complete);
  ASSERT_GE(stalls_among(one), 2);  // the stalls are exercised
  for (const CellResult& c : one.cells)
    EXPECT_EQ(c.verdict, Verdict::kPass) << c.x_m << ", " << c.y_m;
  expect_same_cells(one, two, "1 and 2 threads");
}

TEST(SweepLateFixes, TheFullDeadlineStaysTheCap) {
  // Under a 0.1 s cap, the 200 ms stalls are TIMEOUT even when set aside:
  // their answer comes after the cap, whenever the sweep looks.
  const SweepOptions o = area(10, 10, 90, 90, 2, 0);
  const SweepResult r = sweep_of(test_plugins::kSlowWithPauses, o, 2, 0.1);
  ASSERT_TRUE(r.complete);
  int stalls = 0;
  for (const CellResult& c : r.cells) {
    if (test_plugins::pause_kind(c.x_m, c.y_m) != test_plugins::SlowPause::kStall) continue;
    ++stalls;
    EXPECT_EQ(c.verdict, Verdict::kTimeout) << c.x_m << ", " << c.y_m;
  }
  EXPECT_GE(stalls, 2);
}

}  // namespace
}  // namespace lblcheck::sweep
