// Resident memory of another process, for the harness's leak check of an
// estimator that runs in a process of its own (isolated plugin host, exec:).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>

namespace lblcheck {

// Resident set of process `pid` in bytes (resident pages of /proc/PID/statm
// times the page size); nullopt when it cannot be read (no such process,
// no /proc).
std::optional<int64_t> resident_bytes_of(pid_t pid);

// Resident memory of `pid` and its descendants (process_tree.h), summed;
// nullopt when `pid` itself cannot be read.
std::optional<int64_t> resident_bytes_of_tree(pid_t pid);

}  // namespace lblcheck
