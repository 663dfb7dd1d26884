#include "reports/internal/plot_layout.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "core/errors.h"
#include "reports/internal/axis_ticks.h"
#include "reports/internal/plot_session.h"
#include "reports/internal/plot_text.h"

namespace lblcheck::reports {
namespace {

constexpr double kDigitPx = 11.5;  // width of a digit at the tick label size, rounded up

// Handed to PLplot's label callback: the steps for each axis.
struct TickSteps {
  double x = 1.0, y = 1.0;
};

void label_callback(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer data) {
  const auto* steps = static_cast<const TickSteps*>(data);
  const std::string text = tick_label(value, axis == PL_X_AXIS ? steps->x : steps->y);
  std::strncpy(label, text.c_str(), static_cast<std::size_t>(std::max(length - 1, 0)));
  label[std::max(length - 1, 0)] = '\0';
}

double y_label_displacement(AxisRange y) {
  const int chars = longest_tick_label(y, nice_ticks(y));
  return (chars * kDigitPx + 14.0) / kCharPx + 1.4;
}

}  // namespace

void check_page_size(int width_px, int height_px, const std::string& what) {
  constexpr int kMin = 200, kMax = 8000;  // legible at all / a sane PNG
  if (width_px < kMin || width_px > kMax || height_px < kMin || height_px > kMax)
    throw InputError(what, "figure size " + std::to_string(width_px) + "x" +
                               std::to_string(height_px) + " px is outside 200..8000 px");
}

double text_width_px(std::string_view text, double scale) {
  double em = 0.0;  // in units of the default font size
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((u & 0xC0) == 0x80) continue;  // UTF-8 continuation byte
    if (c == ' ') {
      em += 0.4;
    } else if (std::isupper(u) || std::isdigit(u) || c == '_' || u >= 0x80) {
      em += 0.9;
    } else {
      em += 0.72;
    }
  }
  return em * scale * kCharPx;
}

int left_margin_px(AxisRange y) {
  return static_cast<int>((y_label_displacement(y) + 0.6) * kCharPx) + 8;
}

int right_margin_px(AxisRange x) {
  return static_cast<int>(0.5 * longest_tick_label(x, nice_ticks(x)) * kDigitPx) + 10;
}

void set_viewport(int width_px, int height_px, Margins m, double aspect) {
  const double x0 = static_cast<double>(m.left_px) / width_px;
  const double x1 = 1.0 - static_cast<double>(m.right_px) / width_px;
  const double y0 = static_cast<double>(m.bottom_px) / height_px;
  const double y1 = 1.0 - static_cast<double>(m.top_px) / height_px;
  if (aspect > 0.0) {
    plvpas(x0, x1, y0, y1, aspect);
  } else {
    plvpor(x0, x1, y0, y1);
  }
}

ViewState widen_viewport(int width_px, int height_px, double pad_px) {
  ViewState v{};
  plgvpd(&v.vx0, &v.vx1, &v.vy0, &v.vy1);
  plgvpw(&v.wx0, &v.wx1, &v.wy0, &v.wy1);
  const double dvx = pad_px / width_px, dvy = pad_px / height_px;
  const double dwx = dvx * (v.wx1 - v.wx0) / (v.vx1 - v.vx0);
  const double dwy = dvy * (v.wy1 - v.wy0) / (v.vy1 - v.vy0);
  plvpor(v.vx0 - dvx, v.vx1 + dvx, v.vy0 - dvy, v.vy1 + dvy);
  plwind(v.wx0 - dwx, v.wx1 + dwx, v.wy0 - dwy, v.wy1 + dwy);
  return v;
}

ViewState set_side_panel(int width_px, double gap_px, double panel_px) {
  ViewState v{};
  plgvpd(&v.vx0, &v.vx1, &v.vy0, &v.vy1);
  plgvpw(&v.wx0, &v.wx1, &v.wy0, &v.wy1);
  const double x0 = std::min(v.vx1 + gap_px / width_px, 0.98);
  plvpor(x0, std::min(x0 + panel_px / width_px, 0.999), v.vy0, v.vy1);
  plwind(0.0, 1.0, 0.0, 1.0);
  return v;
}

void restore_viewport(const ViewState& v) {
  plvpor(v.vx0, v.vx1, v.vy0, v.vy1);
  plwind(v.wx0, v.wx1, v.wy0, v.wy1);
}

void draw_grid(const Frame& f) {
  if (!f.grid) return;
  const Ticks xt = nice_ticks(f.x), yt = nice_ticks(f.y);
  plcol0(cmap0::kGrid);
  plwidth(1.0);
  pllsty(1);
  plbox("g", xt.step, 0, "g", yt.step, 0);
}

void draw_frame(const Frame& f) {
  const Ticks xt = nice_ticks(f.x), yt = nice_ticks(f.y);
  TickSteps steps{xt.step, yt.step};
  plslabelfunc(label_callback, &steps);
  plcol0(cmap0::kInk);
  plwidth(1.2);
  pllsty(1);
  plschr(0.0, 0.95);
  // 'o': our labels; 'v': y labels upright; 'i': ticks outwards.
  const char* xopt = f.ticks_outside ? "bcinsto" : "bcnsto";
  const char* yopt = f.ticks_outside ? "bcinstvo" : "bcnstvo";
  plbox(xopt, xt.step, xt.minor_per_major, yopt, yt.step, yt.minor_per_major);
  plslabelfunc(nullptr, nullptr);  // `steps` dies here
  plschr(0.0, 1.0);
  plmtex("b", 2.9, 0.5, 0.5, plot_text(f.x_label).c_str());
  plmtex("l", y_label_displacement(f.y), 0.5, 0.5, plot_text(f.y_label).c_str());
  plschr(0.0, 1.25);
  plmtex("t", 1.3, 0.5, 0.5, plot_text(f.title).c_str());
  plschr(0.0, 1.0);
  plwidth(1.0);
}

}  // namespace lblcheck::reports
