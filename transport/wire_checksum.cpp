#include "transport/wire_checksum.h"

#include <array>

namespace lblcheck::wire {
namespace {

// Slicing-by-8 (eight bytes per step, eight 256-entry tables) because the
// harness checksums every message at over 100,000 messages per second; the
// result is the same as the ten-line bitwise loop of docs/protocol.md.
using CrcTables = std::array<std::array<uint32_t, 256>, 8>;
constexpr CrcTables make_crc_tables() {
  CrcTables t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int bit = 0; bit < 8; ++bit) {
      c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    }
    t[0][i] = c;
  }
  for (uint32_t i = 0; i < 256; ++i) {
    for (size_t k = 1; k < 8; ++k) {
      t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
    }
  }
  return t;
}
constexpr CrcTables kCrc = make_crc_tables();

constexpr char kHexDigits[] = "0123456789abcdef";

int hex_value(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

}  // namespace

uint32_t crc32(std::string_view bytes) {
  uint32_t c = 0xFFFFFFFFu;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  size_t n = bytes.size();
  for (; n >= 8; n -= 8, p += 8) {
    // Byte by byte into the word, so the result does not depend on endianness.
    const uint32_t lo =
        c ^ (uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24);
    c = kCrc[7][lo & 0xFFu] ^ kCrc[6][(lo >> 8) & 0xFFu] ^ kCrc[5][(lo >> 16) & 0xFFu] ^
        kCrc[4][lo >> 24] ^ kCrc[3][p[4]] ^ kCrc[2][p[5]] ^ kCrc[1][p[6]] ^ kCrc[0][p[7]];
  }
  for (; n > 0; --n, ++p) {
    c = kCrc[0][(c ^ *p) & 0xFFu] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFu;
}

void append_sealed_line(std::string& out, std::string_view payload) {
  const uint32_t crc = crc32(payload);
  out.append(payload);
  char tail[10];
  tail[0] = '*';
  for (int i = 0; i < 8; ++i) {
    tail[1 + i] = kHexDigits[(crc >> (28 - 4 * i)) & 0xFu];
  }
  tail[9] = '\n';
  out.append(tail, sizeof tail);
}

std::string seal_line(std::string_view payload) {
  std::string out;
  out.reserve(payload.size() + 10);
  append_sealed_line(out, payload);
  return out;
}

std::string quote_for_reason(std::string_view bytes) {
  constexpr size_t kMaxQuoted = 48;
  std::string out = "'";
  for (size_t i = 0; i < bytes.size() && i < kMaxQuoted; ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHexDigits[c >> 4];
      out += kHexDigits[c & 0xF];
    }
  }
  if (bytes.size() > kMaxQuoted) {
    out += "...";
  }
  return out + "'";
}

bool unseal_line(std::string_view line, std::string_view* payload, std::string* reason) {
  if (!line.empty() && line.back() == '\r') {
    line.remove_suffix(1);
  }
  const size_t star = line.rfind('*');
  if (star == std::string_view::npos || line.size() - star != 9) {
    *reason = "message without a '*XXXXXXXX' checksum: " + quote_for_reason(line);
    return false;
  }
  uint32_t sent = 0;
  for (size_t i = star + 1; i < line.size(); ++i) {
    const int v = hex_value(line[i]);
    if (v < 0) {
      *reason = "message with a malformed checksum: " + quote_for_reason(line);
      return false;
    }
    sent = (sent << 4) | static_cast<uint32_t>(v);
  }
  const std::string_view body = line.substr(0, star);
  if (crc32(body) != sent) {
    *reason = "message with a bad checksum: " + quote_for_reason(line);
    return false;
  }
  *payload = body;
  return true;
}

}  // namespace lblcheck::wire
