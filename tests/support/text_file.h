// A whole file's text, for tests that compare or search what a command wrote
// (empty when the file cannot be read: the comparison then fails visibly).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lblcheck::test_support {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace lblcheck::test_support
