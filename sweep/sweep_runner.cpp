#include "sweep/sweep_runner.h"

#include <chrono>
#include <optional>

#include "core/errors.h"
#include "core/option_problem.h"
#include "sweep/cell_engine.h"
#include "sweep/fingerprint.h"
#include "sweep/internal/partial_log.h"
#include "sweep/leaf_index.h"
#include "sweep/refinement.h"

namespace lblcheck::sweep {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

SweepResult run_sweep(const Scenario& scenario, const SweepOptions& options,
                      const ClientFactory& make_client, const std::string& estimator_identity,
                      const std::filesystem::path& partial_path, const SweepControl& control) {
  require_no_problem(options.validate());
  if (scenario.beacons.empty()) throw InputError(scenario.source, "beacons", "no beacons to sweep");
  if (scenario.ranging.one_way && !options.velocity_end_mps.isZero(0.0))
    throw InputError("--velocity-mps",
                     "a moving vehicle with one-way ranging (" + scenario.source +
                         ": ranging.mode one_way) is not swept: the oracle's motion model is "
                         "two-way; sweep at rest, or run `lblcheck mission`");
  const Clock::time_point start = Clock::now();
  const auto area = sweep_area(scenario, options);

  SweepResult result;
  result.grid =
      SweepGrid::make(area[0], area[1], area[2], area[3], options.spacing_m, options.refine_levels);
  CellEngine engine(scenario, options, make_client, control);
  result.trigger_level = engine.trigger_level();
  result.times_description = engine.times_description();
  result.create_failure = engine.create_failure();
  result.capabilities = engine.capabilities();
  result.estimator_identity = engine.estimator_identity();

  result.fingerprint = sweep_fingerprint(scenario, options, estimator_identity);
  std::optional<PartialLog> log;
  if (!partial_path.empty()) log.emplace(partial_path, result.fingerprint, options.resume);
  const std::vector<CellResult> loaded = log ? log->loaded() : std::vector<CellResult>{};
  size_t loaded_pos = 0;

  LeafIndex leaves(result.grid);
  std::vector<CellTask> tasks = base_tasks(result.grid);
  for (int level = 0; level <= result.grid.max_level && !tasks.empty(); ++level) {
    // Tasks already streamed by an earlier run are taken as they are.
    std::vector<CellResult> out;
    while (out.size() < tasks.size() && loaded_pos < loaded.size()) {
      const CellResult& c = loaded[loaded_pos];
      const CellTask& t = tasks[out.size()];
      if (!(c.key == t.key) || c.x_m != t.x_m || c.y_m != t.y_m) {
        throw InputError(partial_path.string(),
                         "does not match this sweep's cells; rerun without --resume");
      }
      out.push_back(c);
      ++loaded_pos;
    }
    result.resumed_cells += out.size();
    engine.set_base_done(result.cells.size());
    SweepProgress progress;
    progress.level = level;
    progress.level_total = tasks.size();
    const size_t first = out.size();
    const bool done = engine.run(tasks, first, out, log ? &*log : nullptr, progress, start);
    for (CellResult& c : out) {
      leaves.set(c.key, static_cast<int64_t>(result.cells.size()));
      result.cells.push_back(c);
    }
    result.levels_run = level + 1;
    if (!done) break;
    if (level == result.grid.max_level) {
      result.complete = true;
      break;
    }
    tasks = refine_tasks(result.grid, level, result.cells, leaves);
    if (tasks.empty()) result.complete = true;
  }
  result.computed_cells = engine.computed();
  if (log) log->flush();
  result.resources = engine.resources(options.resources);
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace lblcheck::sweep
