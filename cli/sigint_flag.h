// Ctrl-C as data for long subcommands (sweep, fuzz, mission, hil-serve):
// while a SigintFlag lives, SIGINT only sets a flag that the libraries poll
// (their `stop` pointers), so an interrupted run ends cleanly and writes what
// it has computed; waits for an out-of-process estimator end within a tenth
// of a second. A second Ctrl-C ends the process at once, and the previous
// handler comes back on destruction.
#pragma once

#include <atomic>

namespace lblcheck::cli {

class SigintFlag {
 public:
  SigintFlag();
  ~SigintFlag();
  SigintFlag(const SigintFlag&) = delete;
  SigintFlag& operator=(const SigintFlag&) = delete;

  const std::atomic<bool>* flag() const;
  bool raised() const { return flag()->load(); }
};

}  // namespace lblcheck::cli
