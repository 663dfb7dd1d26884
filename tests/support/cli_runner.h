// Runs the built lblcheck binary (path in LBLCHECK_CLI, defined for every test
// target by cmake/LblcheckTesting.cmake) and captures its exit code and
// output, for the end-to-end CLI tests of every folder.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace lblcheck::test_support {

struct RunResult {
  int exit_code = -1;  // -1: the command could not be run or was killed by a signal
  std::string output;  // stdout, then stderr when merged
};

// Runs `lblcheck ARGS` in the current folder (the source root under ctest).
inline RunResult run_cli(const std::string& args, bool merge_stderr = false) {
  const std::string command =
      std::string("'") + LBLCHECK_CLI + "' " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace lblcheck::test_support
