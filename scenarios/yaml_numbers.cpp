#include "scenarios/yaml_numbers.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace lblcheck {
namespace {

// std::from_chars rejects a leading '+', which YAML allows. "+-5" and "++5"
// become empty, so they are refused as not a number.
std::string_view strip_plus(std::string_view text) {
  if (text.empty() || text.front() != '+') {
    return text;
  }
  const std::string_view rest = text.substr(1);
  if (!rest.empty() && (rest.front() == '+' || rest.front() == '-')) {
    return {};
  }
  return rest;
}

bool is_any_of(std::string_view text, std::initializer_list<std::string_view> options) {
  for (auto option : options) {
    if (text == option) {
      return true;
    }
  }
  return false;
}

}  // namespace

NumberStatus parse_yaml_double(std::string_view text, double& value) {
  if (is_any_of(text, {".nan", ".NaN", ".NAN"})) {
    value = std::numeric_limits<double>::quiet_NaN();
    return NumberStatus::kNotFinite;
  }
  const bool negative = !text.empty() && text.front() == '-';
  const std::string_view unsigned_text = negative ? text.substr(1) : strip_plus(text);
  if (is_any_of(unsigned_text, {".inf", ".Inf", ".INF"})) {
    value = negative ? -std::numeric_limits<double>::infinity()
                     : std::numeric_limits<double>::infinity();
    return NumberStatus::kNotFinite;
  }
  const std::string_view body = strip_plus(text);
  if (body.empty()) {
    return NumberStatus::kNotANumber;
  }
  // from_chars also reads "inf", "nan" and "infinity", which YAML treats as
  // strings: only digits, signs, '.', and exponents may appear.
  for (char ch : body) {
    const bool allowed =
        (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '+' || ch == 'e' || ch == 'E';
    if (!allowed) {
      return NumberStatus::kNotANumber;
    }
  }
  const char* end = body.data() + body.size();
  const auto result = std::from_chars(body.data(), end, value);
  if (result.ec == std::errc::result_out_of_range) {
    return NumberStatus::kOutOfRange;
  }
  if (result.ec != std::errc() || result.ptr != end) {
    return NumberStatus::kNotANumber;
  }
  return std::isfinite(value) ? NumberStatus::kOk : NumberStatus::kOutOfRange;
}

NumberStatus parse_yaml_int(std::string_view text, long long& value) {
  const std::string_view body = strip_plus(text);
  if (body.empty()) {
    return NumberStatus::kNotANumber;
  }
  const char* end = body.data() + body.size();
  const auto result = std::from_chars(body.data(), end, value);
  if (result.ec == std::errc::result_out_of_range) {
    return NumberStatus::kOutOfRange;
  }
  if (result.ec != std::errc() || result.ptr != end) {
    return NumberStatus::kNotANumber;
  }
  return NumberStatus::kOk;
}

std::string format_yaml_double(double value) {
  if (std::isnan(value)) {
    return ".nan";
  }
  if (std::isinf(value)) {
    return value > 0 ? ".inf" : "-.inf";
  }
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace lblcheck
