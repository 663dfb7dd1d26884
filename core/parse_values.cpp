#include "core/parse_values.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace lblcheck {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_nan_word(std::string_view s) {
  if (s.size() != 3) return false;
  return std::tolower(static_cast<unsigned char>(s[0])) == 'n' &&
         std::tolower(static_cast<unsigned char>(s[1])) == 'a' &&
         std::tolower(static_cast<unsigned char>(s[2])) == 'n';
}

double parse_one(std::string_view raw, const std::string& option, bool allow_nan) {
  const std::string_view s = trim(raw);
  if (allow_nan && is_nan_word(s)) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size())
    throw InputError(option, "'" + std::string(s) + "' is not a number");
  if (!std::isfinite(v))
    throw InputError(option, "'" + std::string(s) + "' is not finite" +
                                 (allow_nan ? " (write nan for no reply)" : ""));
  return v;
}

}  // namespace

std::vector<double> parse_double_list(std::string_view text, const std::string& option,
                                      bool allow_nan) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(parse_one(text.substr(start, comma - start), option, allow_nan));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

Vec3 parse_vec3(std::string_view text, const std::string& option) {
  const auto v = parse_double_list(text, option, false);
  if (v.size() != 3)
    throw InputError(option, "expected X,Y,Z in metres (x east, y north, z depth down), got '" +
                                 std::string(text) + "'");
  return {v[0], v[1], v[2]};
}

Vec3 parse_offset_m(std::string_view text, const std::string& option) {
  const auto v = parse_double_list(text, option, false);
  if (v.size() != 2 && v.size() != 3)
    throw InputError(option,
                     "expected DX,DY or DX,DY,DZ in metres, got '" + std::string(text) + "'");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

double parse_finite_double(std::string_view text, const std::string& option) {
  return parse_one(text, option, false);
}

std::pair<std::string, std::string> parse_key_value(std::string_view text,
                                                    const std::string& option) {
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError(option, "expected KEY=VALUE, got '" + std::string(text) + "'");
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

}  // namespace lblcheck
