// Mission throughput: the paper's whole lawnmower mission (~316 pings,
// 0.1 s vehicle steps) as fast as possible, per estimator and reply-time
// source. A HIL rig needs far less (one ping every 2 s in realtime); this
// measures the headroom. Run: build/bench/bench_mission
#include <benchmark/benchmark.h>

#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sim/mission_runner.h"
#include "transport/estimator_client.h"

namespace {

using namespace lblcheck;

void fly(benchmark::State& state, const std::string& spec, const std::string& times) {
  const Scenario scenario = load_scenario("paper");
  auto client = open_estimator(spec, EstimatorOptions{});
  client->configure(make_lbl_config(scenario));
  sim::MissionOptions options;
  options.times = times;
  size_t pings = 0;
  for (auto _ : state) {
    const sim::MissionResult r = sim::run_mission(scenario, options, *client);
    pings = r.pings.size();
    benchmark::DoNotOptimize(r.pings.data());
  }
  state.counters["pings"] = static_cast<double>(pings);
  state.counters["pings_per_s"] =
      benchmark::Counter(static_cast<double>(pings), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MissionReferenceExact(benchmark::State& s) {
  fly(s, "builtin:reference", "exact");
}
void BM_MissionPaperLikeExact(benchmark::State& s) {
  fly(s, "builtin:paper-like", "exact");
}
void BM_MissionReferenceImage(benchmark::State& s) {
  fly(s, "builtin:reference", "image");
}

BENCHMARK(BM_MissionReferenceExact)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MissionPaperLikeExact)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MissionReferenceImage)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
