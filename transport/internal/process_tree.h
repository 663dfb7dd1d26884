// Another process and its descendants, read from /proc: the estimator's
// process where it is a child of the harness (isolated plugin host, exec:),
// for the resident-memory meter and the CPU probe of late fixes.
#pragma once

#include <sys/types.h>

#include <optional>
#include <vector>

namespace lblcheck {

// `pid` and its descendants (the children each process's main thread
// started, from /proc/PID/task/PID/children), `pid` first; depth-limited,
// as an estimator's tree is a shell and its command, seldom more. For
// `exec:COMMAND`, whose child is /bin/sh -c COMMAND: the shell need not exec
// its command (dash does not), so the estimator is the shell's child.
std::vector<pid_t> process_tree(pid_t pid);

// CPU time (user + system, every thread) used so far by `pid` and its
// descendants, in seconds; nullopt when `pid`'s clock cannot be read.
std::optional<double> cpu_seconds_of_tree(pid_t pid);

}  // namespace lblcheck
