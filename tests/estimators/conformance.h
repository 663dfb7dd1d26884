// One line enrols an estimator in the whole conformance battery, one gtest
// test per check:
//   LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");
//   LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(Isolated, path, options);
// The spec and options are expressions, evaluated when each test runs.
// Test names: Conformance/<SuiteName>.Check/<check_name_with_underscores>.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "tests/estimators/conformance_battery.h"

namespace lblcheck::conformance {

struct CheckNamePrinter {
  std::string operator()(const ::testing::TestParamInfo<std::string>& info) const {
    std::string out = info.param;
    for (char& c : out)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return out;
  }
};

}  // namespace lblcheck::conformance

#define LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(SuiteName, spec_expr, options_expr)  \
  class SuiteName : public ::testing::TestWithParam<std::string> {};                 \
  TEST_P(SuiteName, Check) {                                                         \
    const ::lblcheck::conformance::CheckResult result =                              \
        ::lblcheck::conformance::run_check(GetParam(), (spec_expr), (options_expr)); \
    EXPECT_TRUE(result.passed) << GetParam() << ": " << result.detail;               \
  }                                                                                  \
  INSTANTIATE_TEST_SUITE_P(                                                          \
      Conformance, SuiteName,                                                        \
      ::testing::ValuesIn(::lblcheck::conformance::conformance_check_names()),       \
      ::lblcheck::conformance::CheckNamePrinter{})

#define LBLCHECK_CONFORMANCE_SUITE(SuiteName, spec_expr) \
  LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(SuiteName, spec_expr, ::lblcheck::EstimatorOptions{})
