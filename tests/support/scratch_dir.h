// A fresh folder for one test's outputs under the system temp folder, named
// by the test and the test process, so that two suites (a Release and a
// sanitizer build, or two clones in CI) can run side by side.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace lblcheck::test_support {

// temp/lblcheck_NAME_PID, removed if it was there; not created (the commands
// under test create their output folders themselves).
inline std::filesystem::path fresh_scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("lblcheck_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace lblcheck::test_support
