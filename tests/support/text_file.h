// A whole file's text, for tests that compare or search what a command wrote
// (empty when the file cannot be read: the comparison then fails visibly),
// and the search itself.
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

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace lblcheck::test_support
