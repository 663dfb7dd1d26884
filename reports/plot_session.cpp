#include "reports/internal/plot_session.h"

#include <plplot/plplot.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/errors.h"
#include "reports/internal/png_info.h"

// LeakSanitizer: fontconfig (loaded by cairo for text) keeps its font cache
// until exit by design, a fixed amount however many figures are drawn. This
// hook is only read by sanitizer builds; it lives here, in the object every
// renderer links, so every binary that draws figures gets it.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\n";
}

namespace lblcheck::reports {
namespace {

std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

std::atomic<bool> g_svg_beside_png{false};

// Without the cairo driver, plinit would prompt on stdin for a device:
// check first and fail with a clear message instead.
bool device_available(const char* device) {
  {
    // plgDevs takes the capacity in n and returns the count.
    constexpr int kCapacity = 256;
    std::array<const char*, kCapacity> menu{}, devs{};
    const char** menu_ptr = menu.data();
    const char** devs_ptr = devs.data();
    int n = kCapacity;
    plgDevs(&menu_ptr, &devs_ptr, &n);
    for (int i = 0; i < n && i < kCapacity; ++i)
      if (devs[static_cast<std::size_t>(i)] &&
          std::strcmp(devs[static_cast<std::size_t>(i)], device) == 0)
        return true;
    return false;
  }
}

bool pngcairo_available() {
  static const bool available = device_available("pngcairo");
  return available;
}

bool svgcairo_available() {
  static const bool available = device_available("svgcairo");
  return available;
}

// An SVG written whole ends with its closing tag.
bool svg_file_complete(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  if (size < 16) return false;
  in.seekg(std::max<std::streamoff>(0, size - 64));
  std::string tail(static_cast<std::size_t>(size - in.tellg()), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  return tail.find("</svg>") != std::string::npos;
}

std::filesystem::path temp_path_for(const std::filesystem::path& target) {
  // pid: other processes; counter: other figures of this process.
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  return target.parent_path() / name;
}

void set_palette() {
  std::array<PLINT, cmap0::kSize> r{}, g{}, b{};
  std::array<PLFLT, cmap0::kSize> a{};
  auto put = [&](int i, Rgb c, double alpha = 1.0) {
    r[i] = c.r;
    g[i] = c.g;
    b[i] = c.b;
    a[i] = alpha;
  };
  put(cmap0::kBackground, {255, 255, 255});
  put(cmap0::kInk, {25, 25, 25});
  put(cmap0::kGrid, {222, 222, 222});
  put(cmap0::kRefLine, {90, 90, 90});
  put(cmap0::kLegendBackground, {255, 255, 255}, 0.88);
  for (int k = 0; k < kSeriesColourCount; ++k) put(series_cmap0(k), series_colour(k));
  for (int k = 0; k < cmap0::kCategoryCount; ++k)
    put(category_cmap0(static_cast<std::size_t>(k)),
        categorical_colour(static_cast<std::size_t>(k)));
  plscmap0a(r.data(), g.data(), b.data(), a.data(), cmap0::kSize);
}

}  // namespace

void set_svg_beside_png(bool on) {
  g_svg_beside_png = on;
}

std::vector<FigureFormat> figure_formats() {
  if (g_svg_beside_png) return {FigureFormat::kPng, FigureFormat::kSvg};
  return {FigureFormat::kPng};
}

std::filesystem::path figure_path(const std::filesystem::path& png_path, FigureFormat format) {
  if (format == FigureFormat::kPng) return png_path;
  std::filesystem::path svg = png_path;
  return svg.replace_extension(".svg");
}

int series_cmap0(int palette_index) {
  return cmap0::kSeriesBase + (palette_index < 0 ? 0 : palette_index % kSeriesColourCount);
}

int category_cmap0(std::size_t category) {
  return cmap0::kCategoryBase + static_cast<int>(category % cmap0::kCategoryCount);
}

PlotSession::PlotSession(const std::filesystem::path& png_path, int width_px, int height_px,
                         FigureFormat format)
    : lock_(plplot_mutex()),
      target_(png_path),
      temp_(temp_path_for(png_path)),
      width_px_(width_px),
      height_px_(height_px),
      format_(format) {
  const bool svg = format == FigureFormat::kSvg;
  if (!(svg ? svgcairo_available() : pngcairo_available()))
    throw SetupError(std::string("PLplot's cairo driver (device ") +
                     (svg ? "svgcairo" : "pngcairo") + ") is not installed");
  // PLplot retries an unopenable output file and then exits the process;
  // find out here instead.
  {
    std::ofstream probe(temp_, std::ios::binary | std::ios::trunc);
    if (!probe) throw InputError(png_path.string(), "cannot write figure (does the folder exist?)");
  }
  plmkstrm(&stream_);
  if (stream_ < 0) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    throw std::runtime_error("PLplot: no free plot stream");
  }
  open_ = true;
  // Errors become a code and a message instead of text on stderr.
  plsError(&error_code_, error_message_);
  plsdev(svg ? "svgcairo" : "pngcairo");
  plsfnam(temp_.c_str());
  plspage(0.0, 0.0, width_px, height_px, 0, 0);
  set_palette();
  plinit();
  pladv(0);
}

PlotSession::~PlotSession() {
  if (open_) {
    plsstrm(stream_);
    plend1();
  }
  std::error_code ec;
  std::filesystem::remove(temp_, ec);  // no-op after a successful finish()
}

void PlotSession::finish() {
  plsstrm(stream_);
  plend1();  // writes and closes the PNG
  open_ = false;
  if (error_code_ != 0) {
    std::string message = error_message_;
    while (!message.empty() && (message.front() == '\n' || message.front() == '*'))
      message.erase(0, 1);
    throw std::runtime_error("PLplot failed rendering " + target_.string() + ": " + message);
  }
  // Cairo's write errors do not reach PLplot's error code: a full disk shows
  // as a file without its end.
  if (format_ == FigureFormat::kSvg) {
    if (!svg_file_complete(temp_))
      throw InputError(target_.string(),
                       "the figure could not be written whole (disk full?); free space and rerun");
    move_into_place();
    return;
  }
  if (!png_file_complete(temp_))
    throw InputError(target_.string(),
                     "the figure could not be written whole (disk full?); free space and rerun");
  const auto size = png_file_size(temp_);
  if (!size || size->width_px != static_cast<std::uint32_t>(width_px_) ||
      size->height_px != static_cast<std::uint32_t>(height_px_))
    throw std::runtime_error("PLplot did not produce the expected " + std::to_string(width_px_) +
                             "x" + std::to_string(height_px_) + " PNG for " + target_.string());
  move_into_place();
}

void PlotSession::move_into_place() {
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw InputError(target_.string(), "cannot move figure into place: " + ec.message());
}

}  // namespace lblcheck::reports
