// Minimal reproducers: a scenario file that holds the single failing ping of
// a region (its worst cell) and the estimator spec, replayable with
// `lblcheck replay FILE --estimator SPEC`.
#pragma once

#include <filesystem>
#include <string>

#include "scenarios/scenario.h"
#include "sweep/cell_ping.h"
#include "sweep/cell_result.h"
#include "sweep/sweep_options.h"

namespace lblcheck::sweep {

// The ping the sweep sent for `cell` (recomputed: pings are pure functions
// of position and seed), as a PingRecord with the truth and a note.
PingRecord recorded_ping(const Scenario& scenario, const SweepOptions& options,
                         const CellResult& cell, const std::string& note);

// The base scenario with `pings:` = {ping} and `estimator:` = estimator.
Scenario reproducer_scenario(const Scenario& scenario, const EstimatorSpec& estimator,
                             const PingRecord& ping);

// The replay command line for a reproducer file (options that change the
// verdict, such as the noise sigma the tolerance was computed for, included).
std::string replay_command(const std::filesystem::path& file, const EstimatorSpec& estimator,
                           const SweepOptions& options);

}  // namespace lblcheck::sweep
