// The sweep engine against in-test estimators with planted discs: regions
// where planted, refinement outlining a hole smaller than the spacing,
// identical results for any thread count, resume after an interruption,
// and the report folder with a replayable reproducer.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include "core/errors.h"
#include "reports/json_io.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sweep/regions.h"
#include "sweep/replay.h"
#include "sweep/report.h"
#include "sweep/sweep_runner.h"
#include "tests/support/paper_scenario.h"
#include "tests/support/scratch_dir.h"
#include "tests/sweep/fake_estimators.h"

namespace lblcheck::sweep {
namespace {

using testing::disc_factory;
using testing::PlantedDisc;

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = test_support::fresh_scratch_dir("sweep_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

SweepOptions coarse(double spacing_m, int levels) {
  SweepOptions o;
  o.spacing_m = spacing_m;
  o.refine_levels = levels;
  o.threads = 2;
  return o;
}

using test_support::paper;

TEST(SweepEngine, FindsThePlantedDiscAsAnEstimatorDefectRegion) {
  const PlantedDisc disc{30, 60, 6, FixKind::kNoFix};
  const SweepResult r = run_sweep(paper(), coarse(4, 0), disc_factory(disc), "disc", {});
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.cells.size(), 625u);
  const auto regions = find_regions(r.grid, r.cells);
  ASSERT_EQ(regions.size(), 1u);
  const Region& reg = regions[0];
  EXPECT_EQ(reg.attribution, Attribution::kEstimatorDefect);
  EXPECT_GT(reg.verdict_counts[static_cast<int>(Verdict::kNoFix)], 0);
  EXPECT_LE(reg.bbox_m[0], 30.0);
  EXPECT_GE(reg.bbox_m[2], 30.0);
  EXPECT_NEAR(reg.centroid_m[0], 30.0, 1.0);
  EXPECT_NEAR(reg.centroid_m[1], 60.0, 1.0);
  // The worst cell is the one nearest the middle of the hole.
  const CellResult& w = r.cells[reg.worst_cell];
  EXPECT_LT(std::hypot(w.x_m - 30, w.y_m - 60), 3.0);
}

TEST(SweepEngine, CorrectEstimatorGivesNoRegion) {
  const SweepResult r = run_sweep(paper(), coarse(5, 2), disc_factory({}), "ok", {});
  ASSERT_TRUE(r.complete);
  EXPECT_TRUE(find_regions(r.grid, r.cells).empty());
  EXPECT_EQ(r.cells.size(), 400u);  // nothing to refine
}

TEST(SweepEngine, RefinementOutlinesAHoleSmallerThanTheSpacing) {
  // Radius 1.2 m against a 4 m spacing: one base cell centre (50, 50) falls
  // inside; the base grid alone makes it a 16 m2 square.
  const PlantedDisc disc{50.5, 49.6, 1.2, FixKind::kNoFix};
  const double true_area = std::numbers::pi * 1.2 * 1.2;
  const SweepResult base = run_sweep(paper(), coarse(4, 0), disc_factory(disc), "hole", {});
  const auto base_regions = find_regions(base.grid, base.cells);
  ASSERT_EQ(base_regions.size(), 1u);
  EXPECT_DOUBLE_EQ(base_regions[0].area_m2, 16.0);

  const SweepResult fine = run_sweep(paper(), coarse(4, 3), disc_factory(disc), "hole", {});
  const auto regions = find_regions(fine.grid, fine.cells);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].area_m2, true_area, 0.2 * true_area);
  EXPECT_NEAR(regions[0].bbox_m[0], 50.5 - 1.2, 0.3);
  EXPECT_NEAR(regions[0].bbox_m[2], 50.5 + 1.2, 0.3);
  EXPECT_NEAR(regions[0].bbox_m[1], 49.6 - 1.2, 0.3);
  EXPECT_NEAR(regions[0].bbox_m[3], 49.6 + 1.2, 0.3);
  EXPECT_NEAR(regions[0].centroid_m[0], 50.5, 0.15);
  // Only the boundary was resampled: far fewer cells than a uniform 4/27 m grid.
  EXPECT_LT(fine.cells.size(), 625u + 2000u);
  EXPECT_EQ(fine.levels_run, 4);
}

TEST(SweepEngine, ResultsAreIdenticalForAnyThreadCount) {
  const PlantedDisc disc{40, 40, 7, FixKind::kOk};
  SweepOptions one = coarse(5, 2);
  one.threads = 1;
  one.tolerance.noise_sigma_s = 2e-5;
  SweepOptions three = one;
  three.threads = 3;
  const SweepResult a = run_sweep(paper(), one, disc_factory(disc), "t", {});
  const SweepResult b = run_sweep(paper(), three, disc_factory(disc), "t", {});
  EXPECT_EQ(cells_csv(a.cells), cells_csv(b.cells));
  EXPECT_GT(a.cells.size(), 400u);  // refinement happened
}

TEST(SweepEngine, AnInterruptedSweepResumesToTheSameCells) {
  const PlantedDisc disc{60, 45, 5, FixKind::kNoFix};
  const auto dir = temp_dir("resume");
  const SweepResult whole =
      run_sweep(paper(), coarse(5, 2), disc_factory(disc), "r", dir / "whole.partial");
  ASSERT_TRUE(whole.complete);
  ASSERT_GT(whole.cells.size(), 450u);  // levels 1 and 2 ran

  // Stop once in the base level, once inside the refinement, then finish.
  SweepOptions o = coarse(5, 2);
  o.stop_after_cells = 150;
  const SweepResult first = run_sweep(paper(), o, disc_factory(disc), "r", dir / "cells.partial");
  EXPECT_FALSE(first.complete);
  EXPECT_LE(first.cells.size(), 150u);
  o.resume = true;
  o.stop_after_cells = 280;  // 400 base cells, then into level 1
  const SweepResult second = run_sweep(paper(), o, disc_factory(disc), "r", dir / "cells.partial");
  EXPECT_FALSE(second.complete);
  EXPECT_EQ(second.resumed_cells, first.cells.size());
  EXPECT_GT(second.cells.size(), 400u);
  // A torn record at the end (killed mid-write) is dropped and recomputed.
  {
    std::ofstream torn(dir / "cells.partial", std::ios::app);
    torn << "1 77 88 0.5";
  }
  o.stop_after_cells.reset();
  const SweepResult last = run_sweep(paper(), o, disc_factory(disc), "r", dir / "cells.partial");
  ASSERT_TRUE(last.complete);
  EXPECT_EQ(last.resumed_cells, second.cells.size());
  EXPECT_EQ(last.resumed_cells + last.computed_cells, whole.cells.size());
  EXPECT_EQ(cells_csv(last.cells), cells_csv(whole.cells));
  std::filesystem::remove_all(dir);
}

TEST(SweepEngine, ResumeRefusesALogOfAnotherSweep) {
  const auto dir = temp_dir("foreign");
  SweepOptions o = coarse(10, 0);
  o.stop_after_cells = 10;
  run_sweep(paper(), o, disc_factory({}), "a", dir / "cells.partial");
  o.resume = true;
  o.spacing_m = 5;  // another sweep
  EXPECT_THROW(run_sweep(paper(), o, disc_factory({}), "a", dir / "cells.partial"), InputError);
  o.spacing_m = 10;
  EXPECT_THROW(run_sweep(paper(), o, disc_factory({}), "other-estimator", dir / "cells.partial"),
               InputError);
  std::filesystem::remove_all(dir);
}

// A correct estimator that raises the stop flag, as SIGINT would, once the
// workers together have asked it for `after` fixes: the stop then comes
// mid-sweep however fast the machine is.
class StopsTheSweepAfter final : public EstimatorClient {
 public:
  StopsTheSweepAfter(std::atomic<int>& fixes, std::atomic<bool>& stop, int after)
      : fixes_(fixes), stop_(stop), after_(after) {}
  void configure(const LblConfig& config) override { inner_.configure(config); }
  void reset() override { inner_.reset(); }
  FixOutcome fix(const Ping& ping) override {
    if (fixes_.fetch_add(1) + 1 == after_) stop_ = true;
    return inner_.fix(ping);
  }
  std::string describe() const override { return inner_.describe(); }

 private:
  testing::DiscDefectEstimator inner_{PlantedDisc{}};
  std::atomic<int>& fixes_;
  std::atomic<bool>& stop_;
  int after_;
};

TEST(SweepEngine, StopFlagFinishesInFlightCellsAndKeepsThem) {
  std::atomic<bool> stop{false};
  std::atomic<int> fixes{0};
  SweepControl control;
  control.stop = &stop;
  const auto dir = temp_dir("stop");
  SweepOptions o = coarse(0.5, 0);  // 40,000 cells
  const auto stops_after_200 = [&] {
    return std::make_unique<StopsTheSweepAfter>(fixes, stop, 200);
  };
  const SweepResult r = run_sweep(paper(), o, stops_after_200, "s", dir / "cells.partial", control);
  EXPECT_FALSE(r.complete);
  // The fix that raised the flag and those in flight with it are kept.
  EXPECT_GE(r.cells.size(), 200u);
  EXPECT_LT(r.cells.size(), 200u + 2 * o.threads);
  o.resume = true;
  const SweepResult rest = run_sweep(paper(), o, disc_factory({}), "s", dir / "cells.partial");
  EXPECT_TRUE(rest.complete);
  EXPECT_EQ(rest.resumed_cells, r.cells.size());
  EXPECT_EQ(rest.cells.size(), 40000u);
  std::filesystem::remove_all(dir);
}

TEST(SweepEngine, CrashesAndWrongFixesAreVerdictsNotExceptions) {
  const SweepResult crash =
      run_sweep(paper(), coarse(5, 0), disc_factory({20, 20, 6, FixKind::kCrash}), "c", {});
  const auto regions = find_regions(crash.grid, crash.cells);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_GT(regions[0].verdict_counts[static_cast<int>(Verdict::kCrash)], 0);
  const SweepResult wrong =
      run_sweep(paper(), coarse(5, 0), disc_factory({80, 20, 6, FixKind::kOk}), "w", {});
  const auto wr = find_regions(wrong.grid, wrong.cells);
  ASSERT_EQ(wr.size(), 1u);
  EXPECT_GT(wr[0].verdict_counts[static_cast<int>(Verdict::kWrongFix)], 0);
  EXPECT_NEAR(wrong.cells[wr[0].worst_cell].err_m, 1.0, 1e-6);
}

TEST(SweepEngine, BadOptionsAreInputErrors) {
  SweepOptions o = coarse(5, 0);
  o.times = "sonar";
  EXPECT_THROW(run_sweep(paper(), o, disc_factory({}), "x", {}), InputError);
  o = coarse(5, 0);
  o.area = std::array<double, 4>{10, 10, 0, 0};
  EXPECT_THROW(run_sweep(paper(), o, disc_factory({}), "x", {}), InputError);
  o = coarse(5, 0);
  o.tolerance.floor_m = -1;
  EXPECT_THROW(run_sweep(paper(), o, disc_factory({}), "x", {}), InputError);
}

TEST(SweepReport, WritesEveryFileAndAReplayableReproducer) {
  const PlantedDisc disc{50, 50, 5, FixKind::kNoFix};
  const SweepOptions o = coarse(5, 1);
  const SweepResult r = run_sweep(paper(), o, disc_factory(disc), "d", {});
  const auto regions = find_regions(r.grid, r.cells);
  ASSERT_EQ(regions.size(), 1u);
  EstimatorSpec spec;
  spec.spec = "builtin:paper-like";
  const auto dir = temp_dir("report");
  write_sweep_report(dir, {paper(), o, spec, r, regions});
  for (const char* f : {"index.html", "cells.csv", "regions.json", "summary.json", "junit.xml",
                        "reproducers/R1.yaml", "figures/verdict.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const std::string csv = slurp(dir / "cells.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "x_m,y_m,verdict,attribution,est_x_m,est_y_m,err_m,oracle_err_m,hdop,level,ix,iy");
  EXPECT_NE(csv.find(",NO_FIX,ESTIMATOR_DEFECT,"), std::string::npos);

  const auto rj = reports::read_json(dir / "regions.json");
  ASSERT_TRUE(rj.is_array());
  ASSERT_EQ(rj.size(), 1u);
  EXPECT_EQ(rj[0]["id"], "R1");
  EXPECT_EQ(rj[0]["attribution"], "ESTIMATOR_DEFECT");
  EXPECT_GT(rj[0]["verdicts"]["NO_FIX"].get<int>(), 0);
  const auto bbox = rj[0]["bbox_m"].get<std::vector<double>>();
  ASSERT_EQ(bbox.size(), 4u);
  EXPECT_LT(bbox[0], 50.0);
  EXPECT_GT(bbox[2], 50.0);
  EXPECT_GT(rj[0]["area_m2"].get<double>(), 0.0);
  EXPECT_EQ(rj[0]["centroid_m"].size(), 2u);
  EXPECT_EQ(rj[0]["reproducer"], "reproducers/R1.yaml");

  const auto sj = reports::read_json(dir / "summary.json");
  EXPECT_EQ(sj["cells"].get<size_t>(), r.cells.size());
  EXPECT_GT(sj["failing_cells"].get<int>(), 0);
  EXPECT_EQ(sj["regions"]["ESTIMATOR_DEFECT"], 1);
  EXPECT_EQ(sj["regions"]["GEOMETRY_LIMIT"], 0);

  const std::string junit = slurp(dir / "junit.xml");
  EXPECT_NE(junit.find("R1 ESTIMATOR_DEFECT"), std::string::npos);
  EXPECT_NE(junit.find("<failure"), std::string::npos);
  EXPECT_NE(junit.find("no_crash"), std::string::npos);

  const std::string html = slurp(dir / "index.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);  // self-contained
  EXPECT_NE(html.find("R1"), std::string::npos);

  // The reproducer holds one ping that still fails, and passes once "fixed".
  const Scenario repro = load_scenario((dir / "reproducers/R1.yaml").string());
  ASSERT_EQ(repro.pings.size(), 1u);
  EXPECT_EQ(repro.estimator.spec, "builtin:paper-like");
  ASSERT_TRUE(repro.pings[0].true_pos_end_m);
  EXPECT_LT(
      std::hypot(repro.pings[0].true_pos_end_m->x() - 50, repro.pings[0].true_pos_end_m->y() - 50),
      5.0);
  testing::DiscDefectEstimator broken(disc), fixed(PlantedDisc{});
  broken.configure(make_lbl_config(repro));
  fixed.configure(make_lbl_config(repro));
  EXPECT_EQ(replay_pings(repro, broken, {}).failing(), 1);
  EXPECT_EQ(replay_pings(repro, fixed, {}).failing(), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lblcheck::sweep
