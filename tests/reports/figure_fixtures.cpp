#include "figure_fixtures.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "reports/palette.h"
#include "tests/support/math_constants.h"

namespace lblcheck::reports::test {
namespace {

using test_support::kNaN;

Series beacons() {
  return {"beacons", {0, 100, 100, 0}, {0, 0, 100, 100}, SeriesStyle::kCircles, colour::kBlack};
}

}  // namespace

LinePlot signal_plot() {
  LinePlot p;
  p.title = "Received signal, source-receiver 43.4 m (image method)";
  p.x_label = "time after emission (s)";
  p.y_label = "voltage (normalised)";
  Series v{"signal", {}, {}, SeriesStyle::kLine, colour::kBlue};
  const double arrivals[] = {0.0282, 0.0384, 0.0593};
  for (int i = 0; i < 4000; ++i) {
    const double t = 0.02 + i * 0.06 / 4000;
    double y = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = t - arrivals[k];
      if (d > 0 && d < 0.01)
        y += (1.0 / (k + 1)) * 0.5 * (1 - std::cos(2 * std::numbers::pi * d / 0.01)) *
             std::sin(2 * std::numbers::pi * 12000 * d) * 0.023;
    }
    v.x.push_back(t);
    v.y.push_back(y);
  }
  p.series.push_back(v);
  p.hlines = {{0.013, "trigger 0.013"}, {0.005, "trigger 0.005"}};
  p.vlines = {{0.0282, "direct 0.0282 s"}, {0.0384, "2 bounces #2"}, {0.0593, "4 bounces"}};
  return p;
}

LinePlot trajectory_plot() {
  LinePlot p;
  p.title = "Mission: true path and LBL fixes";
  p.x_label = "x east (m)";
  p.y_label = "y north (m)";
  p.equal_aspect = true;
  Series path{"true path", {}, {}, SeriesStyle::kLine, colour::kGrey};
  Series fixes{"fixes", {}, {}, SeriesStyle::kPoints, colour::kBlue};
  Series missing{"missing fix", {}, {}, SeriesStyle::kCrosses, colour::kRed};
  for (int lane = 0; lane < 5; ++lane) {
    for (int i = 0; i <= 40; ++i) {
      const double x = 10 + 20 * lane, y = lane % 2 ? 90 - 2 * i : 10 + 2 * i;
      path.x.push_back(x);
      path.y.push_back(y);
      if (i % 2) continue;
      const bool hole = std::hypot(x - 50, y - 50) < 15;
      (hole ? missing : fixes).x.push_back(x + (hole ? 0 : 0.4 * std::sin(i)));
      (hole ? missing : fixes).y.push_back(y + (hole ? 0 : 0.4 * std::cos(i)));
    }
  }
  fixes.x.push_back(kNaN);  // a fix with no position must be skipped, not drawn
  fixes.y.push_back(kNaN);
  p.series = {path, fixes, missing, beacons()};
  return p;
}

Heatmap verdict_map(int n) {
  Heatmap m;
  m.title = "Verdicts: builtin:paper-like, exact times";
  m.x0 = 0;
  m.x1 = 100;
  m.y0 = 0;
  m.y1 = 100;
  m.nx = m.ny = n;
  m.palette = Palette::kCategorical;
  m.category_labels = {"PASS", "NO_FIX", "WRONG_FIX", "CRASH", "TIMEOUT", "INVALID"};
  m.values.resize(static_cast<std::size_t>(n) * n);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      const double x = (ix + 0.5) * 100.0 / n, y = (iy + 0.5) * 100.0 / n;
      const double r = std::hypot(x - 50, y - 50);
      double v = r < 12 ? 2 : r < 16 ? 1 : 0;
      if (x > 80 && y < 15) v = 3;
      if (x > 80 && y > 85) v = 4;
      if (x < 15 && y > 85) v = 5;
      if (x < 8 && y < 8) v = kNaN;
      m.values[static_cast<std::size_t>(iy) * n + ix] = v;
    }
  }
  Series outline{"ESTIMATOR_DEFECT region", {}, {}, SeriesStyle::kLine, colour::kBlack};
  for (int k = 0; k <= 64; ++k) {
    outline.x.push_back(50 + 16 * std::cos(2 * std::numbers::pi * k / 64));
    outline.y.push_back(50 + 16 * std::sin(2 * std::numbers::pi * k / 64));
  }
  m.overlays = {outline, beacons()};
  return m;
}

Heatmap error_map(int n) {
  Heatmap m;
  m.title = "Estimator position error";
  m.colourbar_label = "error (m)";
  m.x0 = 0;
  m.x1 = 100;
  m.y0 = 0;
  m.y1 = 100;
  m.nx = m.ny = n;
  m.log_scale = true;
  m.values.resize(static_cast<std::size_t>(n) * n);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      const double x = (ix + 0.5) * 100.0 / n, y = (iy + 0.5) * 100.0 / n;
      const double r = std::hypot(x - 50, y - 50);
      double v = 1e-3 * std::exp(-r / 10) * 1e3 + 1e-4 * (1 + std::sin(x / 7));
      if (x > 85 && y < 20) v = kNaN;           // cells not swept
      if (ix == n / 3 && iy == n / 3) v = 0.0;  // an exact fix on a log scale
      m.values[static_cast<std::size_t>(iy) * n + ix] = v;
    }
  }
  m.overlays = {beacons()};
  return m;
}

}  // namespace lblcheck::reports::test
