// One PLplot page rendered to one PNG or SVG (internal to the reports library).
// PLplot keeps global state, so a session holds a process-wide lock from
// construction to destruction: figures from several threads are drawn one
// after the other. Each session uses a fresh PLplot stream, so nothing from
// a previous figure leaks into the next.
#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "reports/palette.h"

namespace lblcheck::reports {

// cmap0 indices set up by every session.
namespace cmap0 {
inline constexpr int kBackground = 0, kInk = 1, kGrid = 2, kRefLine = 3, kLegendBackground = 4;
inline constexpr int kSeriesBase = 5;  // series colour k at kSeriesBase + k
inline constexpr int kCategoryBase = kSeriesBase + kSeriesColourCount;
inline constexpr int kCategoryCount = 12;  // category k at kCategoryBase + k % kCategoryCount
inline constexpr int kSize = kCategoryBase + kCategoryCount;
}  // namespace cmap0

enum class FigureFormat { kPng, kSvg };

// The formats every figure is written in: PNG, and SVG too when
// set_svg_beside_png(true) (reports/plot.h).
std::vector<FigureFormat> figure_formats();
// FILE.png for kPng, FILE.svg beside it for kSvg.
std::filesystem::path figure_path(const std::filesystem::path& png_path, FigureFormat format);

int series_cmap0(int palette_index);
int category_cmap0(std::size_t category);

class PlotSession {
 public:
  // Locks, checks the target can be written (InputError if not), and
  // starts a white page of the given size on the pngcairo (or svgcairo) device.
  PlotSession(const std::filesystem::path& path, int width_px, int height_px,
              FigureFormat format = FigureFormat::kPng);
  ~PlotSession();
  PlotSession(const PlotSession&) = delete;
  PlotSession& operator=(const PlotSession&) = delete;

  // Ends the page and moves the file into place. Throws std::runtime_error if
  // PLplot reported an error or the file is not the expected PNG (or SVG).
  void finish();

 private:
  void move_into_place();
  std::unique_lock<std::mutex> lock_;
  std::filesystem::path target_, temp_;
  int width_px_, height_px_;
  FigureFormat format_;
  int stream_ = -1;
  int error_code_ = 0;
  char error_message_[1024] = {};
  bool open_ = false;
};

}  // namespace lblcheck::reports
