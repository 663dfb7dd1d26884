// GoogleTest glue of the conformance kit (header only; link GTest yourself).
// One line enrols an estimator in the whole conformance battery, one gtest
// test per check:
//   LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");
//   LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(Isolated, path, options);
// The spec and options are expressions, evaluated when each test runs.
// Test names: Conformance/<SuiteName>.Check/<check_name_with_underscores>.
// Shared assertions, for one check (the detail is printed on failure):
//   LBLCHECK_EXPECT_CHECK_PASSES("exact fix at the centre", spec[, options]);
//   LBLCHECK_EXPECT_CHECK_FAILS("the turnaround delay is honoured", spec[, options]);
//   LBLCHECK_EXPECT_PROPERTY_HOLDS(property_result);  // a PropertyResult
//   LBLCHECK_EXPECT_PROPERTY_FAILS_WITH(property_result, "WRONG_FIX");
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "lblcheck/conformance/battery.h"
#include "lblcheck/conformance/verdict.h"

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

// Each takes the check's name, the spec and optionally EstimatorOptions.
#define LBLCHECK_EXPECT_CHECK_PASSES(name, ...)                                                    \
  do {                                                                                             \
    const ::lblcheck::conformance::CheckResult lblcheck_check_result_ =                            \
        ::lblcheck::conformance::run_check((name), __VA_ARGS__);                                   \
    EXPECT_TRUE(lblcheck_check_result_.passed) << (name) << ": " << lblcheck_check_result_.detail; \
  } while (0)
#define LBLCHECK_EXPECT_CHECK_FAILS(name, ...)                          \
  do {                                                                  \
    const ::lblcheck::conformance::CheckResult lblcheck_check_result_ = \
        ::lblcheck::conformance::run_check((name), __VA_ARGS__);        \
    EXPECT_FALSE(lblcheck_check_result_.passed)                         \
        << (name) << " passed: " << lblcheck_check_result_.detail;      \
  } while (0)

#define LBLCHECK_EXPECT_PROPERTY_HOLDS(result)                           \
  EXPECT_NE((result).status, ::lblcheck::conformance::CaseStatus::kFail) \
      << (result).finding << ": " << (result).detail
#define LBLCHECK_EXPECT_PROPERTY_FAILS_WITH(result, expected_finding)                          \
  do {                                                                                         \
    EXPECT_EQ((result).status, ::lblcheck::conformance::CaseStatus::kFail) << (result).detail; \
    EXPECT_EQ((result).finding, (expected_finding)) << (result).detail;                        \
  } while (0)
