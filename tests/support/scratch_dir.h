// A fresh folder for one test's outputs under the system temp folder, named
// by the test and the test process, so that two suites (a Release and a
// sanitizer build, or two clones in CI) can run side by side. The folders a
// test process used (and their siblings NAME.log, NAME.csv, ...) are removed
// when it exits, unless a test failed: then they are kept, and named on
// stderr, for a look at what the command under test wrote.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

namespace lblcheck::test_support {

namespace scratch_detail {

class Registry {
 public:
  void add(const std::string& name) { names_.push_back(name); }

  ~Registry() {
    const std::filesystem::path temp = std::filesystem::temp_directory_path();
    if (::testing::UnitTest::GetInstance()->Failed()) {
      for (const std::string& name : names_) {
        std::cerr << "test outputs kept: " << (temp / name).string() << "\n";
      }
      return;
    }
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(temp, ec)) {
      const std::string file = entry.path().filename().string();
      for (const std::string& name : names_) {
        if (file == name || file.starts_with(name + ".")) {
          std::filesystem::remove_all(entry.path(), ec);
        }
      }
    }
  }

 private:
  std::vector<std::string> names_;
};

inline Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace scratch_detail

// temp/lblcheck_NAME_PID, removed if it was there; not created (the commands
// under test create their output folders themselves).
inline std::filesystem::path fresh_scratch_dir(const std::string& name) {
  const std::string folder = "lblcheck_" + name + "_" + std::to_string(::getpid());
  scratch_detail::registry().add(folder);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace lblcheck::test_support
