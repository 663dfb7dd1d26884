// Rendering: real PNGs of the requested size, bad input refused with
// InputError, PLplot re-initialised for every figure, safe from threads.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <thread>

#include "core/errors.h"
#include "figure_fixtures.h"
#include "reports/internal/png_info.h"
#include "reports/plot.h"
#include "tests/support/math_constants.h"

namespace lblcheck::reports {
namespace {

namespace fs = std::filesystem;
using test_support::kNaN;

void expect_png(const fs::path& p, int w, int h) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const auto size = png_file_size(p);
  ASSERT_TRUE(size.has_value()) << p << " is not a PNG";
  EXPECT_EQ(size->width_px, static_cast<std::uint32_t>(w));
  EXPECT_EQ(size->height_px, static_cast<std::uint32_t>(h));
}

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RenderSvg, EachFigureGetsAnSvgBesideItsPngOnlyWhenAsked) {
  const auto dir = test::fresh_dir("svg");
  render_heatmap(test::error_map(8), dir / "off.png");
  render_line_plot(test::signal_plot(), dir / "off_line.png");
  EXPECT_FALSE(fs::exists(dir / "off.svg"));
  EXPECT_FALSE(fs::exists(dir / "off_line.svg"));
  set_svg_beside_png(true);
  render_heatmap(test::error_map(8), dir / "map.png");
  render_line_plot(test::signal_plot(), dir / "line.png");
  set_svg_beside_png(false);
  expect_png(dir / "map.png", 900, 800);
  for (const char* name : {"map.svg", "line.svg"}) {
    const std::string svg = read_text(dir / name);
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name << " is whole";
  }
  // The heatmap's cells are an embedded image, the signal's lines vector paths.
  EXPECT_NE(read_text(dir / "line.svg").find("<path"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(RenderLinePlot, WritesPngOfRequestedSize) {
  const auto dir = test::fresh_dir("line");
  LinePlot p = test::signal_plot();
  p.width_px = 800;
  p.height_px = 450;
  render_line_plot(p, dir / "signal.png");
  expect_png(dir / "signal.png", 800, 450);
  EXPECT_EQ(files_in(dir), 1u) << "no temporary file may be left beside the figure";
}

TEST(RenderLinePlot, EqualAspectTrajectoryWithNaNPoints) {
  const auto dir = test::fresh_dir("trajectory");
  render_line_plot(test::trajectory_plot(), dir / "trajectory.png");
  expect_png(dir / "trajectory.png", 1100, 650);
}

TEST(RenderLinePlot, EmptyAndDegenerateDataStillRender) {
  const auto dir = test::fresh_dir("degenerate");
  LinePlot empty;
  empty.title = "nothing yet";
  render_line_plot(empty, dir / "empty.png");
  expect_png(dir / "empty.png", 1100, 650);

  LinePlot flat;
  flat.series.push_back({"constant", {1, 1, 1}, {5, 5, 5}, SeriesStyle::kPoints});
  flat.series.push_back({"all NaN", {kNaN, kNaN}, {kNaN, 1}, SeriesStyle::kLine});
  flat.series.push_back({"utm", {5e5, 5e5 + 1e-7}, {4e6, 4e6}, SeriesStyle::kCrosses});
  render_line_plot(flat, dir / "flat.png");
  expect_png(dir / "flat.png", 1100, 650);
}

TEST(RenderLinePlot, MismatchedSeriesIsInputError) {
  const auto dir = test::fresh_dir("mismatch");
  LinePlot p;
  p.series.push_back({"bad", {1, 2, 3}, {1, 2}});
  EXPECT_THROW(render_line_plot(p, dir / "bad.png"), InputError);
  EXPECT_EQ(files_in(dir), 0u);
}

TEST(RenderLinePlot, BadLimitsAndSizesAreInputErrors) {
  const auto dir = test::fresh_dir("limits");
  LinePlot p = test::signal_plot();
  p.x_min = 1.0;
  p.x_max = 1.0;
  EXPECT_THROW(render_line_plot(p, dir / "a.png"), InputError);
  p = test::signal_plot();
  p.y_max = kNaN;
  EXPECT_THROW(render_line_plot(p, dir / "b.png"), InputError);
  p = test::signal_plot();
  p.width_px = 0;
  EXPECT_THROW(render_line_plot(p, dir / "c.png"), InputError);
  p.width_px = 100000;
  EXPECT_THROW(render_line_plot(p, dir / "d.png"), InputError);
  EXPECT_EQ(files_in(dir), 0u);
}

TEST(RenderLinePlot, MissingFolderIsInputErrorNotExit) {
  const auto dir = test::fresh_dir("nofolder");
  EXPECT_THROW(render_line_plot(test::signal_plot(), dir / "no" / "such" / "x.png"), InputError);
  // And PLplot is still usable afterwards.
  render_line_plot(test::signal_plot(), dir / "after.png");
  expect_png(dir / "after.png", 1100, 650);
}

TEST(RenderHeatmap, CategoricalWithNaNAndOverlays) {
  const auto dir = test::fresh_dir("verdict");
  render_heatmap(test::verdict_map(101), dir / "verdict.png");
  expect_png(dir / "verdict.png", 900, 800);
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(RenderHeatmap, LogScaleWithNaNZerosAndInfinity) {
  const auto dir = test::fresh_dir("error");
  Heatmap m = test::error_map(51);
  m.values[7] = std::numeric_limits<double>::infinity();
  m.values[8] = -1.0;
  render_heatmap(m, dir / "error.png");
  expect_png(dir / "error.png", 900, 800);
}

TEST(RenderHeatmap, DivergingAndAllNaN) {
  const auto dir = test::fresh_dir("diverging");
  Heatmap m;
  m.title = "signed range error";
  m.colourbar_label = "range error (m)";
  m.palette = Palette::kDiverging;
  m.nx = 3;
  m.ny = 2;
  m.values = {-2, -1, 0, 1, 2, kNaN};
  m.width_px = 640;
  m.height_px = 480;
  render_heatmap(m, dir / "div.png");
  expect_png(dir / "div.png", 640, 480);
  m.values.assign(6, kNaN);
  render_heatmap(m, dir / "nan.png");
  expect_png(dir / "nan.png", 640, 480);
}

TEST(RenderHeatmap, OneCellRenders) {
  const auto dir = test::fresh_dir("onecell");
  Heatmap m;
  m.nx = m.ny = 1;
  m.values = {3.5};
  m.colourbar_label = "HDOP";
  render_heatmap(m, dir / "one.png");
  expect_png(dir / "one.png", 900, 800);
}

TEST(RenderHeatmap, BadGridsAreInputErrors) {
  const auto dir = test::fresh_dir("badgrid");
  Heatmap empty;  // 0 x 0 cells
  EXPECT_THROW(render_heatmap(empty, dir / "a.png"), InputError);
  Heatmap wrong_count;
  wrong_count.nx = wrong_count.ny = 2;
  wrong_count.values = {1, 2, 3};
  EXPECT_THROW(render_heatmap(wrong_count, dir / "b.png"), InputError);
  Heatmap negative = wrong_count;
  negative.nx = -2;
  negative.values = {1, 2, 3, 4};
  EXPECT_THROW(render_heatmap(negative, dir / "c.png"), InputError);
  Heatmap extent = wrong_count;
  extent.values = {1, 2, 3, 4};
  extent.x1 = extent.x0;
  EXPECT_THROW(render_heatmap(extent, dir / "d.png"), InputError);
  Heatmap overlay = extent;
  overlay.x1 = 1;
  overlay.overlays.push_back({"beacons", {1, 2}, {1}, SeriesStyle::kCircles});
  EXPECT_THROW(render_heatmap(overlay, dir / "e.png"), InputError);
  Heatmap category = test::verdict_map(4);
  category.values[5] = 6;  // only 6 labels: 0..5
  EXPECT_THROW(render_heatmap(category, dir / "f.png"), InputError);
  category.values[5] = 1.5;
  EXPECT_THROW(render_heatmap(category, dir / "g.png"), InputError);
  category.category_labels.clear();
  category.values[5] = 1;
  EXPECT_THROW(render_heatmap(category, dir / "h.png"), InputError);
  Heatmap log = extent;
  log.x1 = 1;
  log.log_scale = true;
  log.v_min = 0.0;
  EXPECT_THROW(render_heatmap(log, dir / "i.png"), InputError);
  EXPECT_EQ(files_in(dir), 0u);
}

TEST(Render, SameFigureTwiceGivesValidPngBothTimes) {
  const auto dir = test::fresh_dir("twice");
  for (int i = 0; i < 2; ++i) {
    render_heatmap(test::verdict_map(21), dir / "map.png");
    expect_png(dir / "map.png", 900, 800);
    render_line_plot(test::signal_plot(), dir / "signal.png");
    expect_png(dir / "signal.png", 1100, 650);
  }
  // Overwritten in place, no leftovers.
  EXPECT_EQ(files_in(dir), 2u);
}

TEST(Render, ManyFiguresInOneProcess) {
  // PLplot streams are a fixed pool: each figure must give its stream back.
  const auto dir = test::fresh_dir("many");
  LinePlot p;
  p.series.push_back({"s", {0, 1}, {0, 1}});
  p.width_px = 300;
  p.height_px = 200;
  for (int i = 0; i < 120; ++i) render_line_plot(p, dir / "p.png");
  expect_png(dir / "p.png", 300, 200);
}

TEST(Render, ConcurrentCallersAreSerialised) {
  const auto dir = test::fresh_dir("threads");
  std::vector<std::thread> threads;
  std::vector<int> failures(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      try {
        for (int i = 0; i < 3; ++i) {
          if (t % 2)
            render_heatmap(test::verdict_map(31), dir / ("m" + std::to_string(t) + ".png"));
          else
            render_line_plot(test::trajectory_plot(), dir / ("p" + std::to_string(t) + ".png"));
        }
      } catch (...) {
        failures[static_cast<std::size_t>(t)] = 1;
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(failures[static_cast<std::size_t>(t)], 0);
    const auto name = (t % 2 ? "m" : "p") + std::to_string(t) + ".png";
    expect_png(dir / name, t % 2 ? 900 : 1100, t % 2 ? 800 : 650);
  }
}

TEST(Render, MillionCellHeatmapIsFast) {
  const auto dir = test::fresh_dir("big");
  const Heatmap m = test::verdict_map(1001);
  const auto t0 = std::chrono::steady_clock::now();
  render_heatmap(m, dir / "big.png");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  expect_png(dir / "big.png", 900, 800);
  // ~0.35 s on an idle core here; generous for sanitizer builds and a busy machine.
  EXPECT_LT(s, 8.0);
}

}  // namespace
}  // namespace lblcheck::reports
