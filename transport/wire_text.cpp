#include "transport/internal/wire_text.h"

#include <charconv>
#include <cmath>

#include "transport/wire_checksum.h"

namespace lblcheck::wire {
namespace {

constexpr char kHexUpper[] = "0123456789ABCDEF";

bool needs_escape(unsigned char c) {
  return c <= 0x20 || c >= 0x7F || c == '%' || c == '*';
}

// Cuts at kMaxTextBytes without splitting a UTF-8 sequence.
std::string_view clip_text(std::string_view text) {
  if (text.size() <= kMaxTextBytes) {
    return text;
  }
  size_t end = kMaxTextBytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0u) == 0x80u) {
    --end;
  }
  return text.substr(0, end);
}

bool parse_double(std::string_view token, double* value) {
  if (token == "nan" || token == "-nan" || token == "NaN") {
    *value = std::nan("");
    return true;
  }
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') {
    ++first;  // C's printf never writes it; strtod accepts it
  }
  const auto [ptr, ec] = std::from_chars(first, last, *value);
  return ec == std::errc() && ptr == last && first != last;
}

}  // namespace

void append_uint(std::string& out, uint64_t value) {
  char buf[24];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, ptr);
}

void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  char buf[40];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, ptr);
}

void append_optional_number(std::string& out, const std::optional<double>& value) {
  if (value) {
    append_number(out, *value);
  } else {
    out += '-';
  }
}

void append_text(std::string& out, std::string_view text) {
  text = clip_text(text);
  if (text.empty()) {
    out += '-';
    return;
  }
  if (text == "-") {
    out += "%2D";
    return;
  }
  for (unsigned char c : text) {
    if (needs_escape(c)) {
      out += '%';
      out += kHexUpper[c >> 4];
      out += kHexUpper[c & 0xF];
    } else {
      out += static_cast<char>(c);
    }
  }
}

TokenReader::TokenReader(std::string_view payload, const char* message_name)
    : rest_(payload), message_name_(message_name) {}

void TokenReader::fail(const char* field, const std::string& what) {
  if (!error_.empty()) {
    return;
  }
  error_ = std::string("malformed ") + message_name_ + ": field '" + field + "': " + what;
}

std::string_view TokenReader::token(const char* field) {
  if (!ok()) {
    return {};
  }
  if (rest_.empty()) {
    fail(field, "missing (message too short)");
    return {};
  }
  const size_t space = rest_.find(' ');
  const std::string_view tok = rest_.substr(0, space);
  rest_ = space == std::string_view::npos ? std::string_view() : rest_.substr(space + 1);
  if (tok.empty()) {
    fail(field, "empty (two spaces in a row?)");
  }
  if (space != std::string_view::npos && rest_.empty()) {
    fail(field, "trailing space");
  }
  return tok;
}

uint64_t TokenReader::u64(const char* field, uint64_t max_value) {
  const std::string_view tok = token(field);
  if (!ok()) {
    return 0;
  }
  uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  if (ec != std::errc() || ptr != tok.data() + tok.size()) {
    fail(field, "expected an unsigned integer, got " + quote_for_reason(tok));
    return 0;
  }
  if (value > max_value) {
    fail(field, "value " + std::string(tok) + " exceeds the limit " + std::to_string(max_value));
    return 0;
  }
  return value;
}

double TokenReader::number(const char* field) {
  const std::string_view tok = token(field);
  double value = 0.0;
  if (ok() && !parse_double(tok, &value)) {
    fail(field, "expected a number, got " + quote_for_reason(tok));
  }
  return value;
}

std::optional<double> TokenReader::optional_number(const char* field) {
  const std::string_view tok = token(field);
  if (!ok()) {
    return std::nullopt;
  }
  if (tok == "-") {
    return std::nullopt;
  }
  double value = 0.0;
  if (!parse_double(tok, &value)) {
    fail(field, "expected a number or '-', got " + quote_for_reason(tok));
    return std::nullopt;
  }
  return value;
}

std::string TokenReader::text(const char* field) {
  const std::string_view tok = token(field);
  std::string out;
  if (!ok() || tok == "-") {
    return out;
  }
  out.reserve(tok.size());
  for (size_t i = 0; i < tok.size(); ++i) {
    if (tok[i] != '%') {
      out += tok[i];
      continue;
    }
    const bool complete = i + 2 < tok.size();
    const int hi = complete ? hex_value(tok[i + 1]) : -1;
    const int lo = complete ? hex_value(tok[i + 2]) : -1;
    if (hi < 0 || lo < 0) {
      fail(field, "bad percent escape in " + quote_for_reason(tok));
      return {};
    }
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

bool TokenReader::finish() {
  if (ok() && !rest_.empty()) {
    error_ = std::string("malformed ") + message_name_ + ": unexpected extra fields " +
             quote_for_reason(rest_);
  }
  return ok();
}

}  // namespace lblcheck::wire
