// The sweep engine: every base cell, then adaptive refinement where
// neighbouring verdicts differ, each cell judged against the oracle.
// Worker threads pull cell indices, each with its own estimator client (the
// out-of-process transports are not thread-safe); results are streamed to
// cells.partial in task order, so they are identical for any thread count
// and an interrupted sweep resumes where it stopped.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "sweep/cell_result.h"
#include "sweep/create_failure.h"
#include "sweep/grid.h"
#include "sweep/sweep_options.h"
#include "transport/estimator_client.h"
#include "transport/resource_meter.h"

namespace lblcheck::sweep {

struct SweepProgress {
  int level = 0;
  uint64_t level_done = 0, level_total = 0;
  uint64_t cells_done = 0;  // all levels, including resumed cells
  double elapsed_s = 0.0;
};

struct SweepControl {
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT): finish in-flight cells, stop
  std::function<void(const SweepProgress&)> on_progress;  // called from the calling thread
  // Opens the estimator without the user's --estimator-opt options. When
  // create() refuses the scenario's layout, a client that accepts it without
  // them shows the options were at fault: bad input (InputError, exit 2).
  // Unset: a refusal is the estimator's (see CreateFailure).
  ClientFactory open_without_options;
};

struct SweepResult {
  SweepGrid grid;
  std::vector<CellResult> cells;  // every sample once, in task order; key = its leaf
  bool complete = false;          // false: stopped early; rerun with resume to finish
  uint64_t resumed_cells = 0;     // taken from cells.partial
  uint64_t computed_cells = 0;    // computed by this run
  int levels_run = 0;
  double trigger_level = 0.0;
  std::string times_description;
  std::string capabilities;  // what the estimator declared (EstimatorCapabilities::describe)
  EstimatorIdentity estimator_identity;  // its name and version, for the provenance
  std::string fingerprint;
  double elapsed_s = 0.0;
  std::optional<CreateFailure> create_failure;
  // Latency and resident memory of the cells computed by this run (resumed
  // cells were not timed), over every worker's estimator. Timing: not
  // reproducible, never in cells.csv.
  ResourceSummary resources;
};

// `estimator_identity` (spec and options) enters the resume fingerprint.
// `partial_path` empty: nothing streamed (and options.resume ignored).
// Throws InputError / SetupError for bad input or an estimator that cannot be
// opened; create() crashing, hanging or refusing the layout is a CreateFailure.
SweepResult run_sweep(const Scenario& scenario, const SweepOptions& options,
                      const ClientFactory& make_client, const std::string& estimator_identity,
                      const std::filesystem::path& partial_path, const SweepControl& control = {});

}  // namespace lblcheck::sweep
