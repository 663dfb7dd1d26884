#include "estimators/internal/numeric_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace lblcheck::estimators {
namespace {

// The C struct gives fixed-size buffers: never read past them, even when a
// caller forgot the terminating NUL.
std::string_view bounded(const char (&text)[LBLCHECK_OPTION_LEN]) {
  return std::string_view(text, strnlen(text, LBLCHECK_OPTION_LEN));
}

bool parse_strict_double(std::string_view text, double& value) {
  if (text.empty()) return false;
  const std::string copy(text);
  char* end = nullptr;
  errno = 0;
  value = std::strtod(copy.c_str(), &end);
  return errno == 0 && end == copy.c_str() + copy.size() && std::isfinite(value);
}

std::string known_keys(std::span<const NumericOption> known) {
  if (known.empty()) return "this estimator takes no options";
  std::string out = "known options:";
  for (const NumericOption& option : known) out += std::string(" ") + option.key;
  return out;
}

}  // namespace

std::string parse_numeric_options(const lblcheck_config& config,
                                  std::span<const NumericOption> known, std::span<double> values) {
  if (values.size() < known.size()) return "internal: too few option slots";
  for (size_t i = 0; i < known.size(); ++i) values[i] = known[i].default_value;
  if (config.num_options > LBLCHECK_MAX_OPTIONS)
    return "num_options " + std::to_string(config.num_options) + " exceeds " +
           std::to_string(LBLCHECK_MAX_OPTIONS);
  for (uint32_t o = 0; o < config.num_options; ++o) {
    const std::string_view key = bounded(config.options[o].key);
    const std::string_view text = bounded(config.options[o].value);
    size_t index = known.size();
    for (size_t i = 0; i < known.size(); ++i)
      if (key == known[i].key) index = i;
    if (index == known.size())
      return "unknown option '" + std::string(key) + "' (" + known_keys(known) + ")";
    double value = 0.0;
    if (!parse_strict_double(text, value))
      return "option '" + std::string(key) + "': '" + std::string(text) +
             "' is not a finite number";
    if (value < known[index].min_value || value > known[index].max_value)
      return "option '" + std::string(key) + "': " + std::string(text) + " is outside [" +
             std::to_string(known[index].min_value) + ", " +
             std::to_string(known[index].max_value) + "]";
    values[index] = value;
  }
  return {};
}

}  // namespace lblcheck::estimators
