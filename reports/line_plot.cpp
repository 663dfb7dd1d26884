// render_line_plot: signals, trajectories and per-receiver statistics.
#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>

#include "reports/internal/axis_range.h"
#include "reports/internal/plot_layout.h"
#include "reports/internal/plot_series.h"
#include "reports/internal/plot_session.h"
#include "reports/internal/plot_text.h"
#include "reports/internal/ref_label_layout.h"
#include "reports/plot.h"

namespace lblcheck::reports {
namespace {

constexpr int kRightPx = 30, kTopPx = 58, kBottomPx = 68, kPanelGapPx = 18;
constexpr double kRefLabelScale = 0.8;
// plptex centres text on its reference point: half a label height plus a
// gap keeps the label clear of its line.
constexpr double kRefLabelOffsetPx = 0.5 * kRefLabelScale * kCharPx + 3.0;

bool visible(double value, AxisRange range) {
  return std::isfinite(value) && value >= range.lo && value <= range.hi;
}

void draw_hline(const RefLine& line, AxisRange xr, AxisRange yr) {
  if (!visible(line.value, yr)) return;
  plcol0(cmap0::kRefLine);
  pllsty(2);
  plwidth(1.3);
  pljoin(xr.lo, line.value, xr.hi, line.value);
  pllsty(1);
}

void draw_vline(const RefLine& line, AxisRange xr, AxisRange yr) {
  if (!visible(line.value, xr)) return;
  plcol0(cmap0::kRefLine);
  pllsty(3);
  plwidth(1.3);
  pljoin(line.value, yr.lo, line.value, yr.hi);
  pllsty(1);
}

// Labels go on after the data, so a signal's bursts do not hide them.
void label_hline(const RefLine& line, AxisRange xr, AxisRange yr, WorldPerPixel px) {
  if (!visible(line.value, yr)) return;
  plcol0(cmap0::kRefLine);
  plschr(0.0, kRefLabelScale);
  plptex(xr.hi - 6 * px.x, line.value + kRefLabelOffsetPx * px.y, 1.0, 0.0, 1.0,
         plot_text(line.label).c_str());
  plschr(0.0, 1.0);
}

// Reads upwards, ending just below the top edge (or the label above it),
// left of the line.
void label_vline(const RefLine& line, AxisRange xr, AxisRange yr, WorldPerPixel px,
                 double drop_px) {
  if (!visible(line.value, xr)) return;
  plcol0(cmap0::kRefLine);
  plschr(0.0, kRefLabelScale);
  plptex(line.value - kRefLabelOffsetPx * px.x, yr.hi - (6 + drop_px) * px.y, 0.0, 1.0, 1.0,
         plot_text(line.label).c_str());
  plschr(0.0, 1.0);
}

}  // namespace

void render_line_plot(const LinePlot& plot, const std::filesystem::path& png_path) {
  const std::string what = "line plot '" + plot.title + "' (" + png_path.string() + ")";
  check_page_size(plot.width_px, plot.height_px, what);
  RangeAccumulator xs, ys;
  for (const auto& s : plot.series) {
    check_series(s, what);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xs.add(s.x[i]);
        ys.add(s.y[i]);
      }
    }
  }
  for (const auto& h : plot.hlines) ys.add(h.value);
  for (const auto& v : plot.vlines) xs.add(v.value);
  // Time series fill the width; maps get a margin so edge points show.
  const AxisRange xr =
      resolve_range(xs.range(), plot.x_min, plot.x_max, plot.equal_aspect ? 0.05 : 0.0, what);
  const AxisRange yr = resolve_range(ys.range(), plot.y_min, plot.y_max, 0.06, what);

  const std::vector<int> colours = series_palette_indices(plot.series);
  std::vector<LegendItem> legend;
  for (std::size_t i = 0; i < plot.series.size(); ++i)
    if (!plot.series[i].label.empty())
      legend.push_back(legend_item(plot.series[i], series_cmap0(colours[i])));
  const int max_panel_px = plot.width_px / 3;
  const double legend_scale = legend_scale_to_fit(legend, max_panel_px);
  const int panel_px = legend.empty() ? 0 : legend_width_px(legend, legend_scale) + kPanelGapPx + 6;

  for (const FigureFormat format : figure_formats()) {
    PlotSession session(figure_path(png_path, format), plot.width_px, plot.height_px, format);
    // The last x tick label is centred on the right edge: room for its half.
    const int right_px = std::max(kRightPx, right_margin_px(xr));
    const Margins margins{left_margin_px(yr),
                          plot.equal_aspect ? std::max(right_px, panel_px) : right_px, kTopPx,
                          kBottomPx};
    set_viewport(plot.width_px, plot.height_px, margins,
                 plot.equal_aspect ? yr.span() / xr.span() : 0.0);
    plwind(xr.lo, xr.hi, yr.lo, yr.hi);
    const Frame frame{plot.title, plot.x_label, plot.y_label, xr, yr, false, true};
    draw_grid(frame);

    const WorldPerPixel px = world_per_pixel(plot.width_px, plot.height_px);
    for (const auto& h : plot.hlines) draw_hline(h, xr, yr);
    for (const auto& v : plot.vlines) draw_vline(v, xr, yr);
    for (std::size_t i = 0; i < plot.series.size(); ++i)
      draw_series(plot.series[i], series_cmap0(colours[i]), px, /*halo=*/false);
    std::vector<RefLabel> labels;
    for (const auto& v : plot.vlines)
      labels.push_back({(v.value - xr.lo) / px.x, text_width_px(v.label, kRefLabelScale)});
    const std::vector<double> drops =
        ref_label_drops_px(labels, kRefLabelScale * kCharPx + 2.0, 0.5 * kCharPx);
    for (const auto& h : plot.hlines) label_hline(h, xr, yr, px);
    for (std::size_t i = 0; i < plot.vlines.size(); ++i)
      label_vline(plot.vlines[i], xr, yr, px, drops[i]);
    draw_frame(frame);
    if (plot.equal_aspect) {
      // Maps leave room beside them: the legend goes there, off the data.
      set_side_panel(plot.width_px, kPanelGapPx, panel_px - kPanelGapPx);
      draw_legend(legend, PL_POSITION_TOP | PL_POSITION_LEFT | PL_POSITION_INSIDE, 0.0, 0.0,
                  plot.width_px, legend_scale);
    } else {
      draw_legend(legend, PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE, 0.012, 0.02,
                  plot.width_px, legend_scale);
    }
    session.finish();
  }
}

}  // namespace lblcheck::reports
