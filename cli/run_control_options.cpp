#include "cli/run_control_options.h"

#include <string>

namespace lblcheck::cli {

CLI::Option* add_threads_option(CLI::App& command, int& threads, ZeroThreads zero) {
  const std::string limit = std::to_string(kMaxThreads);
  if (zero == ZeroThreads::kRefused) {
    return command
        .add_option("--threads", threads,
                    "worker threads, 1 .. " + limit +
                        " (default: one per hardware thread); results do not depend on it")
        ->check(CLI::Range(1, kMaxThreads));
  }
  threads = 0;
  return command
      .add_option("--threads", threads,
                  "worker threads, 0 (one per hardware thread) .. " + limit +
                      "; results do not depend on it")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
}

}  // namespace lblcheck::cli
