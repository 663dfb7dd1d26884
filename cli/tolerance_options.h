// --tolerance-m and --tolerance-k, registered once for every subcommand that
// judges fixes against the oracle (sweep, replay, replay-log): WRONG_FIX
// beyond floor_m + k x the oracle's Cramer-Rao bound for the noise in use.
// (--noise-sigma-s stays with each command: a sweep adds that noise, a
// replay says what the recorded pings carry.)
#pragma once
#include <CLI/CLI.hpp>

#include "sweep/verdict.h"

namespace lblcheck::cli {

void add_tolerance_options(CLI::App& command, sweep::ToleranceOptions& tolerance);

}  // namespace lblcheck::cli
