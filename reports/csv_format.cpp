#include "reports/csv_format.h"

#include "reports/number_format.h"
#include "reports/internal/utf8.h"

namespace lblcheck::reports {

CsvField::CsvField(double v) : text_(format_round_trip(v)) {}

CsvField::CsvField(std::optional<double> v) : text_(v ? format_round_trip(*v) : std::string()) {}

CsvField::CsvField(std::string_view text) : text_(valid_utf8(text)) {}

CsvField::CsvField(const char* text) : CsvField(std::string_view(text ? text : "")) {}

CsvField::CsvField(const std::string& text) : CsvField(std::string_view(text)) {}

std::string csv_quote(std::string_view field) {
  const bool needs_quotes =
      field.find_first_of(",\"\r\n") != std::string_view::npos ||
      (!field.empty() && (field.front() == ' ' || field.front() == '\t' || field.back() == ' ' ||
                          field.back() == '\t' || field.front() == '#'));
  if (!needs_quotes) return std::string(field);
  std::string out = "\"";
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_line(std::span<const CsvField> fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_quote(fields[i].text());
  }
  out += '\n';
  return out;
}

}  // namespace lblcheck::reports
