// What every estimator child process of the harness shares, however it is
// started (transport/process_client.h, transport/fork_server_client.h):
// SIGPIPE made a write error, the start itself, and the words for how the
// child ended.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace lblcheck::wire {

// The harness writes to children that may die at any moment: a vanished
// reader must be an EPIPE status, never a SIGPIPE that kills the harness.
void ignore_sigpipe_once();

// The two pipes of a child's stdin and stdout, close-on-exec.
struct ChildPipes {
  int child_stdin = -1;   // the child's end of the harness's requests
  int to_child = -1;      // the harness's end
  int from_child = -1;    // the harness's end
  int child_stdout = -1;  // the child's end of its replies
  void close_child_ends();
  void close_all();
};
// Throws SetupError naming `role`.
ChildPipes make_child_pipes(const std::string& role);

// Starts argv (argv[0] is a path, not searched in PATH) from the spawn
// thread, with stdin_fd and stdout_fd as its stdin and stdout, in a session
// and process group of its own, with SIGPIPE at its default and no signal
// blocked. Throws SetupError naming `role`.
pid_t spawn_child(const std::vector<std::string>& argv, int stdin_fd, int stdout_fd,
                  const std::string& role);

// "the plugin host was killed by signal 11 (SIGSEGV, Segmentation fault)",
// with what the plugin sandbox's signals mean; wait_status -1: unknown.
// `shell`: the child runs a /bin/sh -c command, whose statuses 126, 127 and
// 128+N carry meaning.
std::string describe_wait_status(int wait_status, const std::string& role, bool shell);

// The child was stopped by the plugin sandbox (SANDBOX_VIOLATION).
bool ended_by_sandbox_signal(int wait_status);

}  // namespace lblcheck::wire
