// Isolated plugin sessions started as forks of one waiting plugin host
// (lblcheck-plugin-host --fork-server; transport/internal/fork_server_protocol.h)
// instead of a new process each: a crash or a restart then costs a fork and
// the plugin's own loading, not an exec and the host's dynamic linking. Each
// session is still a process of its own, in its own process group, in the
// same sandbox, speaking the same wire protocol, so a link from here behaves
// as a ProcessLink does (transport/process_client.h).
#pragma once

#include <string>
#include <vector>

#include "transport/wire_client.h"

namespace lblcheck::wire {

// A WireLinkOpener whose links are sessions of one fork server, started with
// host_argv (the host's path and its arguments; --fork-server is added) at
// the first open and again whenever it has ended. Throws SetupError, naming
// `role`, when no session can be started.
WireLinkOpener fork_server_opener(std::vector<std::string> host_argv, std::string role);

}  // namespace lblcheck::wire
