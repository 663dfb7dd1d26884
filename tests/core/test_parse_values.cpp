#include "core/parse_values.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"

namespace lblcheck {
namespace {

TEST(ParseValues, Vec3) {
  const Vec3 v = parse_vec3("1.5, -2,10", "--source");
  EXPECT_EQ(v, Vec3(1.5, -2.0, 10.0));
}

TEST(ParseValues, Vec3WrongCountNamesOption) {
  try {
    parse_vec3("1,2", "--receiver");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--receiver");
  }
}

TEST(ParseValues, RejectsGarbageAndNonFinite) {
  EXPECT_THROW(parse_vec3("1,x,3", "--source"), InputError);
  EXPECT_THROW(parse_vec3("1,inf,3", "--source"), InputError);
  EXPECT_THROW(parse_vec3("1,nan,3", "--source"), InputError);
  EXPECT_THROW(parse_finite_double("", "--r-max"), InputError);
  EXPECT_THROW(parse_finite_double("12abc", "--r-max"), InputError);
}

TEST(ParseValues, NanMeansNoReplyWhenAllowed) {
  const auto v = parse_double_list("0.1,nan,NaN,0.2", "--twtt", true);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[0], 0.1);
  EXPECT_TRUE(std::isnan(v[1]));
  EXPECT_TRUE(std::isnan(v[2]));
  EXPECT_DOUBLE_EQ(v[3], 0.2);
  EXPECT_THROW(parse_double_list("0.1,inf", "--twtt", true), InputError);
}

}  // namespace
}  // namespace lblcheck
