#include "reports/internal/png_info.h"

#include <fstream>
#include <string>

namespace lblcheck::reports {
namespace {

constexpr std::string_view kSignature = "\x89PNG\r\n\x1a\n";
// Signature (8) + chunk length (4) + "IHDR" (4) + width (4) + height (4).
constexpr std::size_t kHeaderBytes = 24;

std::uint32_t big_endian_u32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<std::uint8_t>(b[at + k]);
  return v;
}

}  // namespace

std::optional<PngSize> png_size(std::string_view bytes) {
  if (bytes.size() < kHeaderBytes || bytes.substr(0, 8) != kSignature) return std::nullopt;
  if (big_endian_u32(bytes, 8) != 13 || bytes.substr(12, 4) != "IHDR") return std::nullopt;
  const PngSize size{big_endian_u32(bytes, 16), big_endian_u32(bytes, 20)};
  if (size.width_px == 0 || size.height_px == 0) return std::nullopt;
  return size;
}

std::optional<PngSize> png_file_size(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kHeaderBytes, '\0');
  if (!in.read(head.data(), static_cast<std::streamsize>(head.size()))) return std::nullopt;
  return png_size(head);
}

bool png_file_complete(const std::filesystem::path& path) {
  // Length 0, "IEND", and that chunk's CRC.
  constexpr std::string_view kEnd{"\0\0\0\0IEND\xae\x42\x60\x82", 12};
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() < static_cast<std::streamoff>(kHeaderBytes + kEnd.size())) return false;
  in.seekg(-static_cast<std::streamoff>(kEnd.size()), std::ios::end);
  std::string tail(kEnd.size(), '\0');
  return static_cast<bool>(in.read(tail.data(), static_cast<std::streamsize>(tail.size()))) &&
         tail == kEnd;
}

}  // namespace lblcheck::reports
