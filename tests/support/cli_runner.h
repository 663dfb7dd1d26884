// Runs the built lblcheck binary (path in LBLCHECK_CLI, defined for every test
// target by cmake/LblcheckTesting.cmake), or any command line, and captures
// its exit code and output, for the end-to-end CLI tests of every folder.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

extern char** environ;

namespace lblcheck::test_support {

struct RunResult {
  int exit_code = -1;  // -1: the command could not be run or was killed by a signal
  std::string output;  // stdout, then stderr when merged
};

// Runs a shell command line and captures its exit code and stdout (stdout,
// then stderr, with merge_stderr; else stderr is dropped).
inline RunResult run_command(const std::string& command_line, bool merge_stderr = false) {
  const std::string command = command_line + (merge_stderr ? " 2>&1" : " 2>/dev/null");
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

// Runs `lblcheck ARGS` in the current folder (the source root under ctest).
inline RunResult run_cli(const std::string& args, bool merge_stderr = false) {
  return run_command(std::string("'") + LBLCHECK_CLI + "' " + args, merge_stderr);
}

// Starts `lblcheck ARGS...` in the background (stdout and stderr to
// `log_path`) and returns its pid (-1 on failure), for tests that signal it.
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::string& log_path) {
  std::vector<std::string> all{LBLCHECK_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  if (posix_spawn(&pid, all[0].c_str(), &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits for a spawned command; its exit code, or -1 when a signal ended it.
inline int wait_cli(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace lblcheck::test_support
