// How this process was started, for the provenance of what it writes: the
// command line (shell-quoted so it can be pasted back) and the start time.
// Recorded once by main(); a library used without it reports an empty
// command line and the time of the first query.
#pragma once

#include <string>

namespace lblcheck {

struct Invocation {
  std::string command_line;  // argv joined by spaces, words quoted for a POSIX shell
  std::string started_utc;   // ISO 8601, UTC, seconds: "2026-12-18T18:35:00Z"
};

// Called once, first thing in main().
void record_invocation(int argc, const char* const* argv);

const Invocation& invocation();

// One word quoted for a POSIX shell where it needs it ("a b" -> 'a b').
std::string shell_quote(const std::string& word);

// The time as ISO 8601 UTC with seconds.
std::string iso8601_utc(long long unix_seconds);

}  // namespace lblcheck
