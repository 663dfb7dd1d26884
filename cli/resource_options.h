// The options fuzz and sweep share for what a fix may cost: the real-time
// budget (--fix-deadline-ms) and the leak threshold
// (--leak-threshold-bytes-per-fix), registered once for both.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "transport/resource_meter.h"

namespace lblcheck::cli {

// `run` names what a miss fails in the help ("the run", "the sweep").
void add_resource_options(CLI::App& command, ResourceLimits& limits, const std::string& run);

}  // namespace lblcheck::cli
