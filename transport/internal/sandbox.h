// The sandbox the isolated plugin host enters before it loads the plugin under
// test (untrusted third-party code), as docs/reliability.md describes:
//   - it ends with the harness (PR_SET_PDEATHSIG; processes it forks too);
//   - resource limits: address space, CPU seconds per call, open files,
//     processes, file size (SandboxLimits; SIGXCPU / SIGXFSZ end it);
//   - a seccomp filter (libseccomp) that denies signalling any process but
//     its own, tracing or reading other processes, leaving its session or
//     process group (so one kill of the group ends all it started), and,
//     unless allowed, internet sockets. A denied call ends the host with
//     SIGSYS (from whichever of its processes made it), which the harness
//     records as SANDBOX_VIOLATION; the call itself never runs.
// Linked into lblcheck-plugin-host only.
#pragma once

#include <memory>
#include <string>

#include "transport/estimator_client.h"
#include "transport/sandbox_limits.h"

namespace lblcheck {

// Enters the sandbox for the rest of this process's life (and its
// children's). Returns an empty string, or why it could not be entered.
std::string enter_sandbox(const SandboxLimits& limits);

// Gives every create, reset and fix call of `inner` its CPU budget
// (limits.cpu_s_per_call CPU seconds from the start of the call).
std::unique_ptr<EstimatorClient> with_cpu_budget(std::unique_ptr<EstimatorClient> inner,
                                                 uint64_t cpu_s_per_call);

}  // namespace lblcheck
