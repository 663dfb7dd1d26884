#include "transport/wire_checksum.h"

#include <zlib.h>

namespace lblcheck::wire {
namespace {

constexpr char kHexDigits[] = "0123456789abcdef";

}  // namespace

uint32_t crc32(std::string_view bytes) {
  // zlib's CRC-32 is this very CRC (ISO-HDLC), and fast (braided, several
  // bytes per step): every message of the harness is checksummed.
  uLong c = ::crc32_z(0L, Z_NULL, 0);
  const auto* p = reinterpret_cast<const Bytef*>(bytes.data());
  c = ::crc32_z(c, p, bytes.size());
  return static_cast<uint32_t>(c);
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

}  // namespace lblcheck::wire
