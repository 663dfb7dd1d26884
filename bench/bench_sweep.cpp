// Sweep throughput. The goal: 1,000,000 cells (0.1 m over the
// paper's 100 m square) with the in-process reference estimator, exact
// times and the oracle, report included, in under 30 s on this 2-core
// machine. Run: build/bench/bench_sweep --benchmark_filter=Million
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>

#include "scenarios/scenario.h"
#include "sweep/regions.h"
#include "sweep/report.h"
#include "sweep/sweep_runner.h"
#include "transport/estimator_client.h"

namespace {

using namespace lblcheck;

void run_once(benchmark::State& state, const std::string& spec, double spacing_m, int levels,
              bool report) {
  const Scenario scenario = load_scenario("paper");
  sweep::SweepOptions options;
  options.spacing_m = spacing_m;
  options.refine_levels = levels;
  options.threads = static_cast<int>(state.range(0));
  EstimatorSpec estimator;
  estimator.spec = spec;
  const sweep::ClientFactory factory = [spec] { return open_estimator(spec, EstimatorOptions{}); };
  const auto dir =
      std::filesystem::temp_directory_path() / ("lblcheck-bench-sweep-" + std::to_string(getpid()));
  uint64_t cells = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const sweep::SweepResult r =
        sweep::run_sweep(scenario, options, factory, spec, dir / "cells.partial");
    const auto regions = sweep::find_regions(r.grid, r.cells);
    if (report) sweep::write_sweep_report(dir, {scenario, options, estimator, r, regions});
    cells = r.cells.size();
    benchmark::DoNotOptimize(regions.data());
  }
  std::filesystem::remove_all(dir);
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsIterationInvariantRate);
}

// The goal's figure: 1000 x 1000 cells, report included.
void BM_MillionCellsReference(benchmark::State& state) {
  run_once(state, "builtin:reference", 0.1, 3, true);
}
BENCHMARK(BM_MillionCellsReference)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// The paper's hole at 1 m with 3 refinement levels (outlined to 3.7 cm).
void BM_PaperLikeRefined(benchmark::State& state) {
  run_once(state, "builtin:paper-like", 1.0, 3, true);
}
BENCHMARK(BM_PaperLikeRefined)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
