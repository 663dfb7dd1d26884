// Figures, rendered with PLplot's Cairo driver to PNG. Callers describe a
// figure as data; rendering is serialised internally (PLplot keeps global
// state) and the PNG is written atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lblcheck::reports {

enum class SeriesStyle { kLine, kPoints, kCircles, kCrosses };

struct Series {
  std::string label;  // legend entry; empty = no legend entry
  std::vector<double> x, y;
  SeriesStyle style = SeriesStyle::kLine;
  int colour = -1;  // series palette index (reports/palette.h colour::k...); -1 = next colour
};

struct RefLine {
  double value = 0.0;
  std::string label;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::vector<RefLine> hlines;                       // horizontal reference lines (trigger levels)
  std::vector<RefLine> vlines;                       // vertical reference lines (arrival times)
  std::optional<double> x_min, x_max, y_min, y_max;  // default: fit the data
  bool equal_aspect = false;                         // maps and trajectories
  int width_px = 1100, height_px = 650;
};

enum class Palette { kSequential, kDiverging, kCategorical };

// A scalar field on a regular grid, with a colour bar. values are row-major,
// values[iy * nx + ix] at x = x0 + (ix + 0.5) (x1 - x0) / nx (cell-centred);
// NaN cells are left blank. Values beyond v_min/v_max saturate (the colour
// bar shows a cap); on a log scale values <= 0 draw at the low end. Grids
// finer than the screen keep the worst value of each pixel-sized block
// (largest; furthest from the middle for kDiverging), so one bad cell in a
// million stays visible.
struct Heatmap {
  std::string title, x_label = "x east (m)", y_label = "y north (m)", colourbar_label;
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  int nx = 0, ny = 0;
  std::vector<double> values;
  std::optional<double> v_min, v_max;
  // The smallest value the map distinguishes (values were raised to it, e.g.
  // errors of 1e-10 m shown as 1e-6 m). When every value is at or below it,
  // the map is one colour and the colour bar would show one tick, so a note
  // says so instead.
  std::optional<double> floor;
  bool log_scale = false;
  Palette palette = Palette::kSequential;
  // kCategorical: value k (integer) is drawn in colour k and labelled category_labels[k];
  // the colours follow the verdict order PASS, NO_FIX, WRONG_FIX, CRASH, TIMEOUT, INVALID
  // (green, grey, orange, red, purple, blue; see categorical_colour).
  std::vector<std::string> category_labels;
  std::vector<Series> overlays;  // beacons (kCircles), region outlines (kLine), paths
  int width_px = 900, height_px = 800;
};

// Both throw InputError for unusable input (mismatched x/y sizes, an empty
// or mis-sized grid, bad limits, a folder that cannot be written) and leave
// png_path untouched; safe to call from any thread (calls are serialised).
// With set_svg_beside_png(true), each also writes FILE.svg beside FILE.png
// (vector figures for papers; off by default: it doubles the drawing time).
void render_line_plot(const LinePlot& plot, const std::filesystem::path& png_path);
void render_heatmap(const Heatmap& map, const std::filesystem::path& png_path);
void set_svg_beside_png(bool on);

}  // namespace lblcheck::reports
