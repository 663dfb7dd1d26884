// render_heatmap: verdict maps, error maps, HDOP maps, reply-time errors.
#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reports/internal/axis_ticks.h"
#include "reports/internal/heatmap_grid.h"
#include "reports/internal/plot_layout.h"
#include "reports/internal/plot_series.h"
#include "reports/internal/plot_session.h"
#include "reports/internal/plot_text.h"
#include "reports/palette.h"
#include "reports/plot.h"

namespace lblcheck::reports {
namespace {

// The right margin holds the colour bar or the category legend.
constexpr int kTopPx = 58, kBottomPx = 78, kPanelGapPx = 22;
// Colour bar: the bar, its numbers and its label, side by side.
constexpr int kColourBarPx = 22, kColourBarPanelPx = 140;
constexpr const char* kBlankNote = "blank cells: no value";
constexpr double kNoteScale = 0.8;
// Markers at the map's edge (beacons at the corners) drawn whole.
constexpr double kOverlayPadPx = 12;
constexpr int kRampColours = 256;

// Maps in metres keep equal scales, within reason for odd extents.
double map_aspect(const Heatmap& map) {
  return std::clamp((map.y1 - map.y0) / (map.x1 - map.x0), 0.25, 4.0);
}

Margins margins(const Heatmap& map, int panel_px) {
  return {left_margin_px({map.y0, map.y1}), kPanelGapPx + panel_px, kTopPx, kBottomPx};
}

// The viewport size in pixels that plvpas will choose, for the reduction.
void viewport_pixels(const Heatmap& map, int panel_px, int& cols, int& rows) {
  const Margins m = margins(map, panel_px);
  const double w = std::max(1, map.width_px - m.left_px - m.right_px);
  const double h = std::max(1, map.height_px - m.top_px - m.bottom_px);
  const double aspect = map_aspect(map);
  const double vw = std::min(w, h / aspect);
  cols = std::max(1, static_cast<int>(std::ceil(vw)));
  rows = std::max(1, static_cast<int>(std::ceil(vw * aspect)));
}

void set_colour_map(const Heatmap& map) {
  const int n = map.palette == Palette::kCategorical ? static_cast<int>(map.category_labels.size())
                                                     : kRampColours;
  std::vector<PLINT> r(n), g(n), b(n);
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    const Rgb c = map.palette == Palette::kCategorical
                      ? categorical_colour(static_cast<std::size_t>(i))
                  : map.palette == Palette::kDiverging ? diverging_colour(t)
                                                       : sequential_colour(t);
    r[i] = c.r;
    g[i] = c.g;
    b[i] = c.b;
  }
  plscmap1(r.data(), g.data(), b.data(), n);
}

// Cell (ix, iy) spans [x0 + ix w, x0 + (ix + 1) w]: PLplot's default
// mapping treats the data as nodes (spacing extent / (n - 1)), which would
// stretch a 2 x 2 map's first cell over everything and divide by zero for
// one cell, so the mapping is given explicitly.
struct CellMapping {
  double x0, y0, cell_w, cell_h;
};

void cell_corner(PLFLT ix, PLFLT iy, PLFLT* x, PLFLT* y, PLPointer data) {
  const auto* m = static_cast<const CellMapping*>(data);
  *x = m->x0 + ix * m->cell_w;
  *y = m->y0 + iy * m->cell_h;
}

void draw_image(const ColourGrid& grid, const Heatmap& map) {
  // PLplot wants idata[ix][iy]: column pointers into one buffer. NaN cells
  // are skipped by plimagefr, so they stay blank.
  std::vector<PLFLT> data(static_cast<std::size_t>(grid.nx) * grid.ny);
  std::vector<const PLFLT*> columns(static_cast<std::size_t>(grid.nx));
  for (int ix = 0; ix < grid.nx; ++ix) {
    columns[ix] = data.data() + static_cast<std::size_t>(ix) * grid.ny;
    for (int iy = 0; iy < grid.ny; ++iy)
      data[static_cast<std::size_t>(ix) * grid.ny + iy] =
          grid.values[static_cast<std::size_t>(iy) * grid.nx + ix];
  }
  // Categories sit at the centres of their colour slots: index k maps to
  // (k + 0.5) / n, which plcol1 turns into colour k exactly.
  const bool categorical = map.palette == Palette::kCategorical;
  const double lo = categorical ? -0.5 : grid.range.lo;
  const double hi = categorical ? grid.range.hi + 0.5 : grid.range.hi;
  CellMapping mapping{map.x0, map.y0, (map.x1 - map.x0) / grid.nx, (map.y1 - map.y0) / grid.ny};
  plimagefr(columns.data(), grid.nx, grid.ny, map.x0, map.x1, map.y0, map.y1, lo, hi, lo, hi,
            cell_corner, &mapping);
}

// Log bars spanning under a decade would get one "10^k" label or none: their
// ticks are then spread evenly in log space and labelled with the values.
struct LogLabels {
  double step = 0.0;  // between ticks, in log10 units; 0 = PLplot's decades
};

LogLabels sub_decade_labels(const ColourGrid& grid, const Heatmap& map) {
  const double span = grid.range.hi - grid.range.lo;
  if (!map.log_scale || !(span < 1.0)) return {};
  for (const double step : {0.02, 0.05, 0.1, 0.2, 0.25, 0.5})
    if (span / step <= 6.0) return {step};
  return {0.5};
}

// Two significant digits, in a compact exponent form ("6.3e-3") outside
// 0.01 .. 10^4, so the label fits the panel beside the bar.
void log_value_label(PLINT /*axis*/, PLFLT value, char* label, PLINT length, PLPointer /*data*/) {
  const double v = std::pow(10.0, value);
  const auto size = static_cast<std::size_t>(length);
  if (v >= 0.01 && v < 1e4) {
    std::snprintf(label, size, "%.2g", v);
    return;
  }
  const int exponent = static_cast<int>(std::floor(std::log10(v)));
  const double mantissa = v / std::pow(10.0, exponent);
  std::snprintf(label, size, "%.1fe%d", mantissa, exponent);
}

// In the side panel: the bar at the top, its numbers and label to its right.
// Returns the height it took, in panel-normalised units.
double draw_colour_bar(const ColourGrid& grid, const Heatmap& map, int panel_px,
                       bool leave_room_below) {
  PLINT opt = PL_COLORBAR_IMAGE | PL_COLORBAR_LABEL_RIGHT;
  if (grid.clipped_low) opt |= PL_COLORBAR_CAP_LOW;
  if (grid.clipped_high) opt |= PL_COLORBAR_CAP_HIGH;
  const std::string label = plot_text(map.colourbar_label);
  const char* labels[] = {label.c_str()};
  const PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
  // 'v' upright numbers, 'm' right of the bar, 'l' powers of ten, 'o' ours.
  const LogLabels log_labels = sub_decade_labels(grid, map);
  const char* axis_opts[] = {log_labels.step > 0 ? "bcvmto" : map.log_scale ? "bcvmtl" : "bcvmt"};
  const PLFLT ticks[] = {log_labels.step};
  const PLINT sub_ticks[] = {0};
  const PLFLT range[] = {grid.range.lo, grid.range.hi};
  const PLFLT* values[] = {range};
  const PLINT n_values[] = {2};
  PLFLT width = 0, height = 0;
  plschr(0.0, 0.9);
  // plcolorbar draws its ticks, numbers and label in the current pen colour,
  // which the overlays left at theirs.
  plcol0(cmap0::kInk);
  if (log_labels.step > 0) plslabelfunc(log_value_label, nullptr);
  plcolorbar(&width, &height, opt, PL_POSITION_TOP | PL_POSITION_LEFT | PL_POSITION_INSIDE, 0.02,
             0.03, static_cast<double>(kColourBarPx) / panel_px, leave_room_below ? 0.6 : 0.9,
             cmap0::kBackground, cmap0::kInk, 1, 0.0, 1.0, 0, 0.0, 1, label_opts, labels, 1,
             axis_opts, ticks, sub_ticks, n_values, values);
  plslabelfunc(nullptr, nullptr);
  plschr(0.0, 1.0);
  return 0.03 + height;
}

// True when the map has values and every one is at or below its floor.
bool all_at_floor(const Heatmap& map) {
  if (!map.floor || map.palette == Palette::kCategorical) return false;
  bool any = false;
  for (const double v : map.values) {
    if (std::isnan(v)) continue;
    if (v > *map.floor) return false;
    any = true;
  }
  return any;
}

// In place of the colour bar, top left of the side panel.
void draw_floor_note(const Heatmap& map) {
  const std::string value = tick_label(*map.floor, *map.floor);
  const std::string lines[] = {"every value is", "at or below", "the floor,", value};
  plcol0(cmap0::kInk);
  plschr(0.0, kNoteScale);
  double y = 0.95;
  for (const std::string& line : lines) {
    plptex(0.04, y, 1.0, 0.0, 0.0, plot_text(line).c_str());
    y -= 0.035;
  }
  plschr(0.0, 1.0);
}

}  // namespace

void render_heatmap(const Heatmap& input, const std::filesystem::path& png_path) {
  const std::string what = "heatmap '" + input.title + "' (" + png_path.string() + ")";
  // A map flat at its floor is drawn in the ramp's lowest colour.
  const bool flat_at_floor = all_at_floor(input);
  Heatmap flat;
  if (flat_at_floor) {
    flat = input;
    flat.v_min = *input.floor;
    flat.v_max = input.log_scale ? *input.floor * 10.0 : *input.floor + 1.0;
  }
  const Heatmap& map = flat_at_floor ? flat : input;
  check_page_size(map.width_px, map.height_px, what);
  for (const auto& s : map.overlays) check_series(s, what);

  const bool categorical = map.palette == Palette::kCategorical;
  const std::vector<int> colours = series_palette_indices(map.overlays);
  std::vector<LegendItem> legend;  // categories first, then overlays
  if (categorical) {
    for (std::size_t k = 0; k < map.category_labels.size(); ++k)
      legend.push_back(
          {LegendItem::Kind::kBox, plot_text(map.category_labels[k]), category_cmap0(k), "", 1.0});
  }
  std::vector<LegendItem> overlay_legend;
  for (std::size_t i = 0; i < map.overlays.size(); ++i)
    if (!map.overlays[i].label.empty())
      overlay_legend.push_back(legend_item(map.overlays[i], series_cmap0(colours[i])));
  if (categorical) legend.insert(legend.end(), overlay_legend.begin(), overlay_legend.end());
  const bool any_blank =
      std::any_of(map.values.begin(), map.values.end(), [](double v) { return std::isnan(v); });
  const std::vector<LegendItem>& panel_legend = categorical ? legend : overlay_legend;
  const int max_panel_px = map.width_px / 3;
  const double legend_scale = legend_scale_to_fit(panel_legend, max_panel_px);
  const int note_px = any_blank ? static_cast<int>(text_width_px(kBlankNote, kNoteScale)) + 16 : 0;
  const int panel_px = std::min(std::max({categorical ? 0 : kColourBarPanelPx,
                                          legend_width_px(panel_legend, legend_scale), note_px}),
                                max_panel_px);

  int cols = 0, rows = 0;
  viewport_pixels(map, panel_px, cols, rows);
  const ColourGrid grid = heatmap_colour_grid(map, cols, rows, what);

  for (const FigureFormat format : figure_formats()) {
    PlotSession session(figure_path(png_path, format), map.width_px, map.height_px, format);
    set_colour_map(map);
    set_viewport(map.width_px, map.height_px, margins(map, panel_px), map_aspect(map));
    plwind(map.x0, map.x1, map.y0, map.y1);
    draw_image(grid, map);
    draw_frame(
        {map.title, map.x_label, map.y_label, {map.x0, map.x1}, {map.y0, map.y1}, true, false});

    // Overlays on top of the frame, in a slightly larger viewport.
    const ViewState map_view = widen_viewport(map.width_px, map.height_px, kOverlayPadPx);
    const WorldPerPixel scale = world_per_pixel(map.width_px, map.height_px);
    for (std::size_t i = 0; i < map.overlays.size(); ++i)
      draw_series(map.overlays[i], series_cmap0(colours[i]), scale, /*halo=*/true);
    restore_viewport(map_view);

    set_side_panel(map.width_px, kPanelGapPx, panel_px);
    double used_from_top = 0.0;
    if (categorical) {
      used_from_top = draw_legend(legend, PL_POSITION_TOP | PL_POSITION_LEFT | PL_POSITION_INSIDE,
                                  0.0, 0.0, map.width_px, legend_scale);
    } else if (flat_at_floor) {
      draw_floor_note(map);
      used_from_top = 0.2;
    } else {
      used_from_top =
          draw_colour_bar(grid, map, panel_px, !overlay_legend.empty() || grid.any_blank);
      draw_legend(overlay_legend, PL_POSITION_BOTTOM | PL_POSITION_LEFT | PL_POSITION_INSIDE, 0.0,
                  0.0, map.width_px, legend_scale);
    }
    if (grid.any_blank) {
      plcol0(cmap0::kInk);
      plschr(0.0, kNoteScale);
      plptex(0.02, std::max(1.0 - used_from_top - 0.04, 0.05), 1.0, 0.0, 0.0, kBlankNote);
      plschr(0.0, 1.0);
    }
    session.finish();
  }
}

}  // namespace lblcheck::reports
