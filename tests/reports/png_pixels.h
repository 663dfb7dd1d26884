// Test helper: decode a PNG with libpng to check colours at given pixels.
// Only built where libpng is found (LBLCHECK_HAVE_LIBPNG).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace lblcheck::reports::test {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major from the top, 3 bytes a pixel
  std::array<int, 3> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

std::optional<RgbImage> read_rgb_png(const std::filesystem::path& path);

}  // namespace lblcheck::reports::test
