// The plugin host's --fork-server mode (transport/internal/fork_server_protocol.h):
// serves session starts on the control channel. Linked into
// lblcheck-plugin-host only.
#pragma once

#include <sys/types.h>

namespace lblcheck::fork_server {

// Serves the harness on `control_fd` until it closes the channel. Returns
// true in each session (a forked child, its stdin and stdout the ones the
// harness passed, in a session and process group of its own, ending with
// this host), with *server_pid this host's pid; false in the host itself
// once it is done, after killing and reaping what sessions remain.
bool serve_session_starts(int control_fd, pid_t* server_pid);

}  // namespace lblcheck::fork_server
