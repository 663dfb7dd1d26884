// For the tests that install this build and build projects against it: a
// fresh temporary folder removed afterwards, and paths quoted for a shell.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

namespace lblcheck::test_support {

inline std::string quoted(const std::filesystem::path& p) {
  std::string out = "'";  // (+= rather than "'" + ...: dodges a GCC 12 -Wrestrict false alarm)
  out += p.string();
  out += "'";
  return out;
}

// A test fixture owning root_, a fresh folder under the temporary directory.
class TempRootTest : public ::testing::Test {
 protected:
  explicit TempRootTest(std::string name) : name_(std::move(name)) {}
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / (name_ + "-XXXXXX")).string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::filesystem::path root_;

 private:
  std::string name_;
};

}  // namespace lblcheck::test_support
