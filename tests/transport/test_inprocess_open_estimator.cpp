// The estimator factory's parsing of specs: clear errors for malformed ones
// before any transport is tried.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "lblcheck_test_plugins.h"
#include "transport/estimator_client.h"

namespace lblcheck {
namespace {

std::string open_error(const std::string& spec) {
  try {
    open_estimator(spec, {});
  } catch (const SetupError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "message: " << (text)

TEST(OpenEstimator, EmptySpecListsTheForms) {
  EXPECT_HAS(open_error(""), "builtin:NAME, PATH.so, exec:COMMAND, tcp://HOST:PORT");
}

TEST(OpenEstimator, UnknownBuiltinListsTheKnownOnes) {
  EXPECT_HAS(open_error("builtin:refrence"), "known: paper-like, reference");
}

TEST(OpenEstimator, ABareBuiltinNameGetsAHint) {
  EXPECT_HAS(open_error("paper-like"), "did you mean builtin:paper-like?");
}

TEST(OpenEstimator, MalformedTcpAddresses) {
  EXPECT_HAS(open_error("tcp://vehicle"), "no port given");
  EXPECT_HAS(open_error("tcp://:5000"), "no host given");
  for (const char* bad : {"tcp://vehicle:0", "tcp://vehicle:65536", "tcp://vehicle:12ab",
                          "tcp://vehicle:", "tcp://vehicle:-1"})
    EXPECT_HAS(open_error(bad), "1..65535");
}

TEST(OpenEstimator, ExecWithoutACommand) {
  EXPECT_HAS(open_error("exec:"), "no command after exec:");
}

TEST(OpenEstimator, BuiltinsAndInProcessPluginsOpen) {
  EXPECT_NE(open_estimator("builtin:reference", {})->describe().find("reference 1.0.0"),
            std::string::npos);
  EstimatorOptions options;
  options.in_process = true;
  EXPECT_NE(open_estimator(test_plugins::kReferencePlugin, options)->describe().find("in-process"),
            std::string::npos);
}

}  // namespace
}  // namespace lblcheck
