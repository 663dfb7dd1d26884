// Page layout shared by the figure renderers (internal): pixel margins turned
// into PLplot's normalised viewport, the axis frame with our own tick labels.
#pragma once

#include <string>
#include <string_view>

#include "reports/internal/axis_range.h"

namespace lblcheck::reports {

// PLplot's cairo page is 72 dpi: its default character height (6 mm, the
// font size) is this many pixels; mtex displacements are in these units.
inline constexpr double kCharPx = 17.0;

// Estimated width in pixels of `text` at `scale` x the default size (DejaVu
// Sans, calibrated on rendered figures, generous for capitals): enough to
// size panels so that labels are not cut off at the page edge.
double text_width_px(std::string_view text, double scale);

struct Margins {
  int left_px, right_px, top_px, bottom_px;
};

// Throws InputError naming `what` unless 200 <= width, height <= 8000 px.
void check_page_size(int width_px, int height_px, const std::string& what);

// Left margin that fits the y tick labels of `y` and the y axis label.
int left_margin_px(AxisRange y);
// Right margin that fits half of the widest x tick label of `x`.
int right_margin_px(AxisRange x);

// Sets the viewport inside the margins; with `aspect` > 0 the largest
// centred box of that height/width ratio.
void set_viewport(int width_px, int height_px, Margins m, double aspect = 0.0);

// Sets a viewport `pad_px` larger on each side than the current one, with
// the window scaled to match, so markers at the map's edge are not clipped.
// Returns the previous viewport and window for restore_viewport.
struct ViewState {
  double vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1;
};
ViewState widen_viewport(int width_px, int height_px, double pad_px);
void restore_viewport(const ViewState& v);

// Viewport of `panel_px` width starting `gap_px` right of the current one,
// as tall as it, with window [0, 1] x [0, 1]: where legends and colour bars
// go. Returns the previous state for restore_viewport.
ViewState set_side_panel(int width_px, double gap_px, double panel_px);

struct Frame {
  std::string title, x_label, y_label;
  AxisRange x, y;
  bool ticks_outside = false;  // maps: ticks must not hide cells
  bool grid = false;           // light grid lines at major ticks
};
// Grid (under everything drawn later) is drawn by draw_grid; the box, tick
// labels, axis labels and title by draw_frame.
void draw_grid(const Frame& f);
void draw_frame(const Frame& f);

}  // namespace lblcheck::reports
