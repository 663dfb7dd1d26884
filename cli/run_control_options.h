// The options every long run shares, registered once: --threads (with the
// one limit of core/run_control.h), and Ctrl-C as the run's stop flag.
#pragma once
#include <CLI/CLI.hpp>
#include <memory>

#include "cli/sigint_flag.h"
#include "core/run_control.h"

namespace lblcheck::cli {

// What an explicit 0 means.
enum class ZeroThreads {
  kOnePerCore,  // 0 (the default): one per hardware thread
  kRefused,     // 1 .. kMaxThreads only; left out: one per hardware thread
};

// Registers --threads bound to `threads`, checked at parse time against
// 1 (or 0) .. kMaxThreads.
CLI::Option* add_threads_option(CLI::App& command, int& threads,
                                ZeroThreads zero = ZeroThreads::kOnePerCore);

// Registers --threads bound to control.threads.
inline CLI::Option* add_run_control_options(CLI::App& command, RunControl& control) {
  return add_threads_option(command, control.threads);
}

// While it lives, Ctrl-C sets control.stop (see sigint_flag.h) and the run
// ends cleanly with what it computed; the previous handler comes back after.
class InterruptibleRun {
 public:
  explicit InterruptibleRun(RunControl& control) : control_(control) {
    control_.stop = interrupt_.flag();
  }
  ~InterruptibleRun() { control_.stop = nullptr; }
  InterruptibleRun(const InterruptibleRun&) = delete;
  InterruptibleRun& operator=(const InterruptibleRun&) = delete;

 private:
  SigintFlag interrupt_;
  RunControl& control_;
};

}  // namespace lblcheck::cli
