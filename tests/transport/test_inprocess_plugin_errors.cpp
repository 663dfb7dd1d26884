// Loading a plugin into this process: each way a file can fail to be a
// usable plugin is a SetupError that says which.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <fstream>

#include "core/errors.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/scratch_dir.h"
#include "transport/internal/inprocess_client.h"

namespace lblcheck {
namespace {

std::string load_error(const std::string& path) {
  try {
    EstimatorOptions options;
    options.in_process = true;
    open_estimator(path, options)
        ->configure(LblConfig{{Beacon{"A", Vec3(0, 0, 10)}, Beacon{"B", Vec3(9, 0, 10)}}, 1500, 0});
  } catch (const SetupError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "message: " << (text)

TEST(InProcessPluginErrors, MissingFile) {
  EXPECT_HAS(load_error("/nonexistent/plugin.so"), "no such plugin file");
}

TEST(InProcessPluginErrors, AFileThatIsNotASharedLibrary) {
  const std::string path =
      test_support::fresh_scratch_dir("inprocess_not_a_plugin").string() + ".so";
  std::ofstream(path) << "plain text\n";
  const std::string message = load_error(path);
  std::remove(path.c_str());
  EXPECT_HAS(message, "cannot load the plugin");
  EXPECT_HAS(message, path);
}

TEST(InProcessPluginErrors, ALibraryWithoutTheEntrySymbol) {
  EXPECT_HAS(load_error(test_plugins::kAbiNoEntry), "no symbol lblcheck_estimator_entry");
}

TEST(InProcessPluginErrors, AnEntryThatReturnsNoTable) {
  EXPECT_HAS(load_error(test_plugins::kAbiNullTable), "returned no table");
}

TEST(InProcessPluginErrors, ATableTooSmallForItsFunctions) {
  const std::string message = load_error(test_plugins::kAbiShortTable);
  EXPECT_HAS(message, "8 bytes");
  // The four functions are what is needed; the appended capabilities are not.
  EXPECT_HAS(message,
             "needs at least " + std::to_string(offsetof(lblcheck_estimator_api, capabilities)));
}

TEST(InProcessPluginErrors, AnotherAbiVersionNamesBoth) {
  const std::string message = load_error(test_plugins::kAbiVersion2);
  EXPECT_HAS(message, std::string(test_plugins::kAbiVersion2) +
                          " was built for lblcheck ABI 2, this lblcheck speaks ABI 1");
}

TEST(InProcessPluginErrors, ATableWithANullFunction) {
  EXPECT_HAS(load_error(test_plugins::kAbiMissingFunction), "lacks a function");
}

TEST(InProcessPluginErrors, AGoodPluginLoads) {
  EXPECT_EQ(load_error(test_plugins::kReferencePlugin), "");
}

TEST(InProcessPluginErrors, CheckEstimatorApiRefusesNull) {
  EXPECT_THROW(check_estimator_api(nullptr, "x"), SetupError);
}

}  // namespace
}  // namespace lblcheck
