// Ctrl-C as data for long subcommands (sweep, fuzz, mission, hil-serve):
// while a SigintFlag lives, SIGINT only sets a flag that the libraries poll
// (their `stop` pointers), so an interrupted run ends cleanly and writes what
// it has computed. The previous handler comes back on destruction, so a
// second Ctrl-C after the run still ends the process.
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
