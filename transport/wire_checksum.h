// Per-message checksum of the wire protocol (docs/protocol.md): every line is
// "<payload>*<crc32 as 8 hex digits>\n". CRC-32 rather than an NMEA-style XOR
// because XOR is blind to reordered characters ("1.25" vs "1.52") and to any
// two errors in the same bit column; CRC-32 catches both, and the bitwise form
// is ten lines of C on an embedded computer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace lblcheck::wire {

// CRC-32/ISO-HDLC (the zlib/Ethernet CRC, computed by zlib): reflected, poly
// 0xEDB88320, init and final xor 0xFFFFFFFF. crc32("123456789") == 0xCBF43926.
uint32_t crc32(std::string_view bytes);

// Appends "*XXXXXXXX\n" (lower-case hex) to payload.
std::string seal_line(std::string_view payload);
void append_sealed_line(std::string& out, std::string_view payload);

// Checks one received line (without its '\n'; a trailing '\r' is tolerated)
// and returns its payload in *payload. On failure returns false and writes a
// reason that quotes the start of the line.
bool unseal_line(std::string_view line, std::string_view* payload, std::string* reason);

// The value of one hexadecimal digit (either case), or -1 for another char.
int hex_value(char c);

// The start of a received line, made printable, for error reasons.
std::string quote_for_reason(std::string_view bytes);

}  // namespace lblcheck::wire
