// The part of a sweep that computes cells: one metered estimator client per
// worker thread (the out-of-process transports are not thread-safe), the
// read-only state they share, and a runner that computes a list of tasks
// and hands the results to a sink in task order. A whole sweep
// (sweep_runner.h) and one shard of a sharded sweep both compute through it,
// so a cell is the same whichever computed it.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "sweep/cell_sink.h"
#include "sweep/refinement.h"
#include "sweep/sweep_runner.h"

namespace lblcheck::sweep {

class CellEngine {
 public:
  using Clock = std::chrono::steady_clock;

  // Opens and configures every worker's client (a bad spec fails here,
  // before any work). `budget`: compute at most this many cells (test hook).
  CellEngine(const Scenario& scenario, const SweepOptions& options,
             const ClientFactory& make_client, const SweepControl& control);
  ~CellEngine();
  CellEngine(const CellEngine&) = delete;
  CellEngine& operator=(const CellEngine&) = delete;

  double trigger_level() const;
  const std::string& times_description() const;
  const std::string& capabilities() const;
  // The estimator's name and version (of the first worker's client).
  const EstimatorIdentity& estimator_identity() const;
  const std::optional<CreateFailure>& create_failure() const;

  // Computes tasks[first..) (tasks before `first` are already in `out`),
  // appending each to `sink` (may be null) in task order. Returns false when
  // stopped early; `out` then holds the contiguous prefix done.
  bool run(const std::vector<CellTask>& tasks, size_t first, std::vector<CellResult>& out,
           CellSink* sink, SweepProgress progress, Clock::time_point start);
  // Cells done before this run() call, for the progress figures.
  void set_base_done(uint64_t n);
  uint64_t computed() const;

  // Latency and resident memory over every worker's estimator so far.
  ResourceSummary resources(const ResourceLimits& limits);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace lblcheck::sweep
