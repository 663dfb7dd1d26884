// What the scale tests share: a fresh scratch folder per test (created), and
// a file's bytes.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/scratch_dir.h"

namespace lblcheck::test_support {

inline std::filesystem::path scale_scratch(const std::string& name) {
  const std::filesystem::path d = fresh_scratch_dir(name);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace lblcheck::test_support
