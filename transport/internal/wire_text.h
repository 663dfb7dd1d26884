// Token-level encoding of the wire protocol (docs/protocol.md): a payload is
// tokens separated by single spaces; numbers round-trip exactly; "-" marks an
// absent value; free text is percent-encoded so it never holds a space, a '*'
// or a control character.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lblcheck::wire {

// Longest free-text field (reason, description) after decoding; longer text
// is cut when encoded so that every message stays under kMaxLineBytes.
inline constexpr size_t kMaxTextBytes = 1000;

void append_uint(std::string& out, uint64_t value);
// Shortest text that reads back to the same double (bit-identical across
// transports); NaN is written "nan", infinities "inf" and "-inf".
void append_number(std::string& out, double value);
// "-" when absent.
void append_optional_number(std::string& out, const std::optional<double>& value);
// Percent-encodes every byte outside '!'..'~' and '%', '*'; empty text is "-",
// and the one-character text "-" is "%2D".
void append_text(std::string& out, std::string_view text);

// Reads the tokens of one payload, field by field. The first failure is kept
// as a reason naming the message and the field; later reads return defaults,
// so a decoder reads all fields and checks ok() once.
class TokenReader {
 public:
  TokenReader(std::string_view payload, const char* message_name);

  std::string_view token(const char* field);
  uint64_t u64(const char* field, uint64_t max_value);
  double number(const char* field);                          // nan/inf allowed
  std::optional<double> optional_number(const char* field);  // "-" = absent
  std::string text(const char* field);
  // Fails unless every token was read.
  bool finish();
  // Tokens remain (and no failure so far): where a later protocol version
  // appended fields, the decoder reads them only then.
  bool has_more() const { return ok() && !rest_.empty(); }

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  void fail(const char* field, const std::string& what);

 private:
  std::string_view rest_;
  const char* message_name_;
  std::string error_;
};

}  // namespace lblcheck::wire
