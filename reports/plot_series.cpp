#include "reports/internal/plot_series.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "reports/internal/plot_layout.h"
#include "reports/internal/plot_session.h"
#include "reports/internal/plot_text.h"

namespace lblcheck::reports {
namespace {

constexpr double kLineWidth = 2.0;
constexpr double kHaloWidth = 5.0;
constexpr double kCircleRadiusPx = 7.0;
constexpr double kDotRadiusPx = 2.6;
constexpr double kCrossHalfPx = 5.0;
constexpr int kPolygonSides = 20;
constexpr double kLegendSamplePx = 34;
// Box or line sample, gaps and frame around the text (measured).
constexpr double kLegendFixedPx = 72;

bool finite(double x, double y) {
  return std::isfinite(x) && std::isfinite(y);
}

// Each maximal run of finite points as one polyline.
void draw_polyline(const Series& s, double width, int colour) {
  plcol0(colour);
  plwidth(width);
  std::vector<PLFLT> xs, ys;
  auto emit = [&] {
    if (xs.size() >= 2) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    xs.clear();
    ys.clear();
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!finite(s.x[i], s.y[i])) {
      emit();
      continue;
    }
    xs.push_back(s.x[i]);
    ys.push_back(s.y[i]);
  }
  emit();
}

void polygon_at(double x, double y, double rx, double ry, std::vector<PLFLT>& px,
                std::vector<PLFLT>& py) {
  px.resize(kPolygonSides + 1);
  py.resize(kPolygonSides + 1);
  for (int k = 0; k <= kPolygonSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kPolygonSides;
    px[k] = x + rx * std::cos(a);
    py[k] = y + ry * std::sin(a);
  }
}

void draw_markers(const Series& s, int colour, WorldPerPixel px_scale, bool halo) {
  std::vector<PLFLT> px, py;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double x = s.x[i], y = s.y[i];
    if (!finite(x, y)) continue;
    switch (s.style) {
      case SeriesStyle::kPoints:
        if (halo) {
          polygon_at(x, y, (kDotRadiusPx + 1.2) * px_scale.x, (kDotRadiusPx + 1.2) * px_scale.y, px,
                     py);
          plcol0(cmap0::kBackground);
          plfill(kPolygonSides, px.data(), py.data());
        }
        polygon_at(x, y, kDotRadiusPx * px_scale.x, kDotRadiusPx * px_scale.y, px, py);
        plcol0(colour);
        plfill(kPolygonSides, px.data(), py.data());
        break;
      case SeriesStyle::kCircles:
        // White inside so a beacon reads as a marker over any colour map.
        polygon_at(x, y, kCircleRadiusPx * px_scale.x, kCircleRadiusPx * px_scale.y, px, py);
        plcol0(cmap0::kBackground);
        plfill(kPolygonSides, px.data(), py.data());
        plcol0(colour);
        plwidth(2.5);
        plline(kPolygonSides + 1, px.data(), py.data());
        break;
      case SeriesStyle::kCrosses: {
        const double dx = kCrossHalfPx * px_scale.x, dy = kCrossHalfPx * px_scale.y;
        for (int pass = halo ? 0 : 1; pass < 2; ++pass) {
          plcol0(pass == 0 ? cmap0::kBackground : colour);
          plwidth(pass == 0 ? kHaloWidth : kLineWidth);
          pljoin(x - dx, y - dy, x + dx, y + dy);
          pljoin(x - dx, y + dy, x + dx, y - dy);
        }
        break;
      }
      case SeriesStyle::kLine:
        break;
    }
  }
}

}  // namespace

WorldPerPixel world_per_pixel(int page_width_px, int page_height_px) {
  PLFLT vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1;
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  plgvpw(&wx0, &wx1, &wy0, &wy1);
  return {(wx1 - wx0) / ((vx1 - vx0) * page_width_px),
          (wy1 - wy0) / ((vy1 - vy0) * page_height_px)};
}

void check_series(const Series& s, const std::string& what) {
  if (s.x.size() != s.y.size())
    throw InputError(what, "series '" + s.label + "' has " + std::to_string(s.x.size()) +
                               " x values but " + std::to_string(s.y.size()) + " y values");
}

std::vector<int> series_palette_indices(const std::vector<Series>& series) {
  std::vector<int> out;
  int next = 0;
  for (const auto& s : series) out.push_back(s.colour >= 0 ? s.colour : next++);
  return out;
}

void draw_series(const Series& s, int cmap0_index, WorldPerPixel scale, bool halo) {
  pllsty(1);
  if (s.style == SeriesStyle::kLine) {
    if (halo) draw_polyline(s, kHaloWidth, cmap0::kBackground);
    draw_polyline(s, kLineWidth, cmap0_index);
  } else {
    draw_markers(s, cmap0_index, scale, halo);
  }
  plwidth(1.0);
}

LegendItem legend_item(const Series& s, int cmap0_index) {
  LegendItem item;
  item.text = plot_text(s.label);
  item.cmap0_index = cmap0_index;
  switch (s.style) {
    case SeriesStyle::kLine:
      item.kind = LegendItem::Kind::kLine;
      break;
    case SeriesStyle::kPoints:
      item.kind = LegendItem::Kind::kSymbol;
      item.symbol = "\u25CF";  // ●
      item.symbol_scale = 0.5;
      break;
    case SeriesStyle::kCircles:
      item.kind = LegendItem::Kind::kSymbol;
      item.symbol = "\u25CB";  // ○
      break;
    case SeriesStyle::kCrosses:
      item.kind = LegendItem::Kind::kSymbol;
      item.symbol = "\u00D7";  // ×
      break;
  }
  return item;
}

int legend_width_px(const std::vector<LegendItem>& items, double text_scale) {
  double text_px = 0;
  for (const auto& item : items) text_px = std::max(text_px, text_width_px(item.text, text_scale));
  return items.empty() ? 0 : static_cast<int>(std::ceil(kLegendFixedPx + text_px));
}

double legend_scale_to_fit(const std::vector<LegendItem>& items, int max_px) {
  const double natural = legend_width_px(items) - kLegendFixedPx;
  if (natural <= 0 || kLegendFixedPx + natural <= max_px) return kLegendTextScale;
  return std::max(0.55, kLegendTextScale * (max_px - kLegendFixedPx) / natural);
}

double draw_legend(const std::vector<LegendItem>& items, int position, double x, double y,
                   int page_width_px, double text_scale) {
  if (items.empty()) return 0.0;
  const auto n = static_cast<PLINT>(items.size());
  std::vector<PLINT> opts, text_colours, box_colours, box_patterns, line_colours, line_styles,
      symbol_colours, symbol_numbers;
  std::vector<PLFLT> box_scales, box_widths, line_widths, symbol_scales;
  std::vector<const char*> texts, symbols;
  for (const auto& item : items) {
    opts.push_back(item.kind == LegendItem::Kind::kLine     ? PL_LEGEND_LINE
                   : item.kind == LegendItem::Kind::kSymbol ? PL_LEGEND_SYMBOL
                                                            : PL_LEGEND_COLOR_BOX);
    text_colours.push_back(cmap0::kInk);
    texts.push_back(item.text.c_str());
    box_colours.push_back(item.cmap0_index);
    box_patterns.push_back(0);
    box_scales.push_back(0.9);
    box_widths.push_back(1.0);
    line_colours.push_back(item.cmap0_index);
    line_styles.push_back(1);
    line_widths.push_back(kLineWidth + 0.5);
    symbol_colours.push_back(item.cmap0_index);
    symbol_scales.push_back(item.symbol_scale);
    symbol_numbers.push_back(1);
    symbols.push_back(item.symbol.c_str());
  }
  PLFLT vx0, vx1, vy0, vy1;
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  const double sample_width = kLegendSamplePx / ((vx1 - vx0) * page_width_px);
  PLFLT width = 0, height = 0;
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, x, y,
           sample_width, cmap0::kLegendBackground, cmap0::kGrid, 1, 0, 1, n, opts.data(), 0.8,
           text_scale, 2.0, 0.0, text_colours.data(), texts.data(), box_colours.data(),
           box_patterns.data(), box_scales.data(), box_widths.data(), line_colours.data(),
           line_styles.data(), line_widths.data(), symbol_colours.data(), symbol_scales.data(),
           symbol_numbers.data(), symbols.data());
  return height;
}

}  // namespace lblcheck::reports
