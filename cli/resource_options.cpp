#include "cli/resource_options.h"

namespace lblcheck::cli {

void add_resource_options(CLI::App& command, ResourceLimits& limits, const std::string& run) {
  command
      .add_option(
          "--fix-deadline-ms", limits.fix_deadline_ms,
          "real-time budget per fix, ms: any fix over it is a DEADLINE_MISS, a failure of " + run +
              " (0 = no deadline; latency is always measured and reported)")
      ->capture_default_str();
  command
      .add_option("--leak-threshold-bytes-per-fix", limits.leak_threshold_bytes_per_fix,
                  "LEAK when the estimator's resident memory grows faster than this, judged over "
                  "at least 2000 fixes and 4 MiB of growth (isolated plugins and exec: only)")
      ->capture_default_str();
}

}  // namespace lblcheck::cli
