// What the sandbox of the isolated plugin host allows (docs/reliability.md):
// resource limits with defaults a user can raise, and whether the network is
// open. The harness writes them on the host's command line (--sandbox SPEC);
// the host enters the sandbox (transport/sandbox.h) before it loads the plugin.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace lblcheck {

struct SandboxLimits {
  bool enabled = true;
  uint64_t address_space_mib = 8192;  // RLIMIT_AS; 0: unlimited
  uint64_t cpu_s_per_call = 60;       // CPU seconds per create, reset or fix (RLIMIT_CPU)
  uint64_t open_files = 1024;         // RLIMIT_NOFILE
  // RLIMIT_NPROC counts every process and thread of the user: 0 here means
  // "the user's tasks when the harness started, plus 512".
  uint64_t processes = 0;
  uint64_t file_size_mib = 4096;  // RLIMIT_FSIZE: the largest file it may write
  bool network = false;           // sockets of the internet families
  pid_t harness_pid = 0;          // the host ends at once when this parent is gone
};

// The environment variable a user sets to change the defaults, e.g.
// LBLCHECK_SANDBOX="address_space_mib=32768,network=1", or "off".
inline constexpr const char* kSandboxEnvironment = "LBLCHECK_SANDBOX";

// "key=value,key=value" (keys as the fields above, network=0|1), or "off".
// Throws SetupError naming `where` and the key.
SandboxLimits parse_sandbox_spec(std::string_view text, const std::string& where);
// The inverse, every field written (harness_pid as harness_pid=N).
std::string format_sandbox_spec(const SandboxLimits& limits);

// The defaults, changed by $LBLCHECK_SANDBOX, with processes resolved and
// harness_pid this process. Throws SetupError for a bad variable.
SandboxLimits sandbox_limits_for_harness();

}  // namespace lblcheck
