#include "scenarios/yaml_numbers.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace lblcheck {
namespace {

TEST(YamlNumbers, ReadsYamlCoreSchemaFloats) {
  double v = 0;
  EXPECT_EQ(parse_yaml_double("12", v), NumberStatus::kOk);
  EXPECT_EQ(v, 12.0);
  EXPECT_EQ(parse_yaml_double("-1.5", v), NumberStatus::kOk);
  EXPECT_EQ(v, -1.5);
  EXPECT_EQ(parse_yaml_double("+3", v), NumberStatus::kOk);
  EXPECT_EQ(v, 3.0);
  EXPECT_EQ(parse_yaml_double("1e-6", v), NumberStatus::kOk);
  EXPECT_EQ(v, 1e-6);
  EXPECT_EQ(parse_yaml_double(".5", v), NumberStatus::kOk);
  EXPECT_EQ(v, 0.5);
}

TEST(YamlNumbers, SpecialValuesAreReportedAsNotFinite) {
  double v = 0;
  EXPECT_EQ(parse_yaml_double(".nan", v), NumberStatus::kNotFinite);
  EXPECT_TRUE(std::isnan(v));
  EXPECT_EQ(parse_yaml_double("-.Inf", v), NumberStatus::kNotFinite);
  EXPECT_EQ(v, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(parse_yaml_double("+.inf", v), NumberStatus::kNotFinite);
  EXPECT_EQ(v, std::numeric_limits<double>::infinity());
  EXPECT_EQ(parse_yaml_double("1e999", v), NumberStatus::kOutOfRange);
}

TEST(YamlNumbers, RefusesTextThatIsNotAYamlNumber) {
  double v = 0;
  for (const char* text :
       {"", "abc", "nan", "inf", "infinity", "1e", "0x10", "1,5", "+-5", "++5", "1 2", "10m"}) {
    EXPECT_EQ(parse_yaml_double(text, v), NumberStatus::kNotANumber) << "'" << text << "'";
  }
}

TEST(YamlNumbers, IntegersAreWholeNumbersOnly) {
  long long v = 0;
  EXPECT_EQ(parse_yaml_int("10", v), NumberStatus::kOk);
  EXPECT_EQ(v, 10);
  EXPECT_EQ(parse_yaml_int("+7", v), NumberStatus::kOk);
  EXPECT_EQ(v, 7);
  EXPECT_EQ(parse_yaml_int("-3", v), NumberStatus::kOk);
  EXPECT_EQ(v, -3);
  EXPECT_EQ(parse_yaml_int("10.0", v), NumberStatus::kNotANumber);
  EXPECT_EQ(parse_yaml_int("1e1", v), NumberStatus::kNotANumber);
  EXPECT_EQ(parse_yaml_int("99999999999999999999", v), NumberStatus::kOutOfRange);
}

TEST(YamlNumbers, PrintsShortestText) {
  EXPECT_EQ(format_yaml_double(20.0), "20");
  EXPECT_EQ(format_yaml_double(0.005), "0.005");
  EXPECT_EQ(format_yaml_double(0.2841), "0.2841");
  EXPECT_EQ(format_yaml_double(std::nan("")), ".nan");
  EXPECT_EQ(format_yaml_double(-std::numeric_limits<double>::infinity()), "-.inf");
}

// Any double, from its bit pattern (covers subnormals, huge values, -0).
RC_GTEST_PROP(YamlNumbers, EveryFiniteDoubleRoundTripsExactly, (uint64_t bits)) {
  double value = 0;
  std::memcpy(&value, &bits, sizeof value);
  RC_PRE(std::isfinite(value));
  double back = 0;
  RC_ASSERT(parse_yaml_double(format_yaml_double(value), back) == NumberStatus::kOk);
  RC_ASSERT(std::memcmp(&back, &value, sizeof value) == 0);
}

}  // namespace
}  // namespace lblcheck
