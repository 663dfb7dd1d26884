// Minimal PNG inspection: enough to check that a figure is a real PNG of the
// requested size before it is embedded in a page or accepted by a test.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

namespace lblcheck::reports {

struct PngSize {
  std::uint32_t width_px = 0, height_px = 0;
};

// The size from the IHDR chunk when `bytes` start with the PNG signature
// followed by a well-formed IHDR; nullopt otherwise.
std::optional<PngSize> png_size(std::string_view bytes);

// Same, reading the first bytes of the file; nullopt if it cannot be read.
std::optional<PngSize> png_file_size(const std::filesystem::path& path);

// True when the file ends with the PNG end chunk (IEND): a PNG cut short by
// a full disk or a failed write does not.
bool png_file_complete(const std::filesystem::path& path);

}  // namespace lblcheck::reports
