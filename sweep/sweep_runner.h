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
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "sweep/cell_result.h"
#include "sweep/grid.h"
#include "sweep/sweep_options.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {

// Opens a fresh client for one worker (called once per worker, on the calling thread).
using ClientFactory = std::function<std::unique_ptr<EstimatorClient>()>;

struct SweepProgress {
  int level = 0;
  uint64_t level_done = 0, level_total = 0;
  uint64_t cells_done = 0;  // all levels, including resumed cells
  double elapsed_s = 0.0;
};

struct SweepControl {
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT): finish in-flight cells, stop
  std::function<void(const SweepProgress&)> on_progress;  // called from the calling thread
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
  std::string fingerprint;
  double elapsed_s = 0.0;
};

// `estimator_identity` (spec and options) enters the resume fingerprint.
// `partial_path` empty: nothing streamed (and options.resume ignored).
// Throws InputError / SetupError for bad input or an estimator that cannot be opened.
SweepResult run_sweep(const Scenario& scenario, const SweepOptions& options,
                      const ClientFactory& make_client, const std::string& estimator_identity,
                      const std::filesystem::path& partial_path, const SweepControl& control = {});

}  // namespace lblcheck::sweep
