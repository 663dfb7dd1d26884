// Drawing of series and legends on the current PLplot page (internal to the
// reports library; callers hold a PlotSession). Markers are drawn in pixel
// sizes so beacons look the same on a 100 m map and a 10 km one.
#pragma once

#include <string>
#include <vector>

#include "reports/plot.h"

namespace lblcheck::reports {

// World units per output pixel in the current viewport and window.
struct WorldPerPixel {
  double x = 1.0, y = 1.0;
};
WorldPerPixel world_per_pixel(int page_width_px, int page_height_px);

// Throws InputError naming `what` when x and y differ in length.
void check_series(const Series& s, const std::string& what);

// Assigns a palette index to every series: its own colour, or the next
// unused one in order for colour = -1.
std::vector<int> series_palette_indices(const std::vector<Series>& series);

// Non-finite points are skipped; lines break at them. `halo` draws a white
// outline under lines and markers so they stay visible over a colour map.
void draw_series(const Series& s, int cmap0_index, WorldPerPixel scale, bool halo);

struct LegendItem {
  enum class Kind { kLine, kSymbol, kBox } kind = Kind::kLine;
  std::string text;
  int cmap0_index = 0;
  std::string symbol;         // kSymbol only
  double symbol_scale = 1.0;  // glyphs differ in size: match the drawn markers
};
LegendItem legend_item(const Series& s, int cmap0_index);

inline constexpr double kLegendTextScale = 0.85;

// Width in pixels a legend of these items needs at `text_scale`.
int legend_width_px(const std::vector<LegendItem>& items, double text_scale = kLegendTextScale);

// The text scale (<= kLegendTextScale, >= 0.55) at which the legend fits in
// `max_px`: long region names shrink rather than run off the page.
double legend_scale_to_fit(const std::vector<LegendItem>& items, int max_px);

// A legend box in the current viewport; `position` is a PL_POSITION_*
// combination, x/y its offsets in viewport-normalised units. Returns the
// legend's height in the same units (0 for no items).
double draw_legend(const std::vector<LegendItem>& items, int position, double x, double y,
                   int page_width_px, double text_scale = kLegendTextScale);

}  // namespace lblcheck::reports
