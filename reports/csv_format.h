// CSV fields and lines (RFC 4180 quoting), shared by the atomic writer and
// the append-mode writer so both produce byte-identical rows.
#pragma once

#include <concepts>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace lblcheck::reports {

// One field, already formatted: numbers shortest round-trip, NaN / nullopt /
// none() as an empty field (a missing value), text as given.
class CsvField {
 public:
  CsvField() = default;
  CsvField(double v);  // NOLINT(google-explicit-constructor): rows are brace lists
  template <std::integral T>
  CsvField(T v) : text_(std::to_string(v)) {}  // NOLINT(google-explicit-constructor)
  CsvField(std::optional<double> v);           // NOLINT(google-explicit-constructor)
  CsvField(std::string_view text);             // NOLINT(google-explicit-constructor)
  CsvField(const char* text);                  // NOLINT(google-explicit-constructor)
  CsvField(const std::string& text);           // NOLINT(google-explicit-constructor)
  static CsvField none() { return CsvField(); }

  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// `field` quoted when it holds a comma, quote, CR/LF, leading/trailing
// blanks (a reader would trim them) or starts with '#' (a comment marker).
std::string csv_quote(std::string_view field);

// The fields joined by commas, quoted as needed, ending in '\n'.
std::string csv_line(std::span<const CsvField> fields);

}  // namespace lblcheck::reports
