#include <gtest/gtest.h>

#include <array>
#include <cstring>

#include "estimators/internal/numeric_options.h"

namespace lblcheck::estimators {
namespace {

constexpr std::array<NumericOption, 2> kKnown{{
    {"stall_threshold_m", 5.0, 0.0, 100.0},
    {"max_iterations", 20.0, 1.0, 1000.0},
}};

lblcheck_config with_options(std::initializer_list<std::pair<const char*, const char*>> kv) {
  lblcheck_config config{};
  config.struct_size = sizeof(config);
  for (const auto& [key, value] : kv) {
    std::strncpy(config.options[config.num_options].key, key, LBLCHECK_OPTION_LEN - 1);
    std::strncpy(config.options[config.num_options].value, value, LBLCHECK_OPTION_LEN - 1);
    ++config.num_options;
  }
  return config;
}

TEST(NumericOptions, DefaultsWhenNoneGiven) {
  std::array<double, 2> values{};
  EXPECT_EQ(parse_numeric_options(with_options({}), kKnown, values), "");
  EXPECT_EQ(values[0], 5.0);
  EXPECT_EQ(values[1], 20.0);
}

TEST(NumericOptions, GivenValueReplacesTheDefault) {
  std::array<double, 2> values{};
  EXPECT_EQ(parse_numeric_options(with_options({{"stall_threshold_m", "0"}}), kKnown, values), "");
  EXPECT_EQ(values[0], 0.0);
  EXPECT_EQ(values[1], 20.0);
}

TEST(NumericOptions, UnknownKeyIsNamedWithTheKnownOnes) {
  std::array<double, 2> values{};
  const std::string error =
      parse_numeric_options(with_options({{"stall_treshold_m", "0"}}), kKnown, values);
  EXPECT_NE(error.find("unknown option 'stall_treshold_m'"), std::string::npos) << error;
  EXPECT_NE(error.find("stall_threshold_m"), std::string::npos) << error;
}

TEST(NumericOptions, NonNumbersAndOutOfRangeValuesAreRefused) {
  std::array<double, 2> values{};
  for (const char* bad : {"", "abc", "5m", "nan", "inf", "1e999", "-1", "101"}) {
    const std::string error =
        parse_numeric_options(with_options({{"stall_threshold_m", bad}}), kKnown, values);
    EXPECT_NE(error.find("stall_threshold_m"), std::string::npos) << "value '" << bad << "'";
  }
}

TEST(NumericOptions, UnterminatedBuffersAreReadWithinBounds) {
  lblcheck_config config = with_options({});
  config.num_options = 1;
  std::memset(config.options[0].key, 'k', LBLCHECK_OPTION_LEN);  // no NUL anywhere
  std::memset(config.options[0].value, '1', LBLCHECK_OPTION_LEN);
  std::array<double, 2> values{};
  const std::string error = parse_numeric_options(config, kKnown, values);
  EXPECT_NE(error.find(std::string(LBLCHECK_OPTION_LEN, 'k')), std::string::npos);
}

TEST(NumericOptions, OptionCountOverTheAbiLimitIsRefused) {
  lblcheck_config config = with_options({});
  config.num_options = LBLCHECK_MAX_OPTIONS + 1;
  std::array<double, 2> values{};
  EXPECT_NE(parse_numeric_options(config, kKnown, values), "");
}

}  // namespace
}  // namespace lblcheck::estimators
