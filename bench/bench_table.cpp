// Speed of reply-time tables, measured here, never asserted:
// building the paper's table with the image model at 1 m spacing (101 x 101
// nodes x 4 beacons, trigger detection included) on 1 and 2 threads, the
// same at the high trigger level (later arrivals: the slower general scan),
// and bilinear lookups per second (what the HIL mission does in real time).
//   bench_table --benchmark_filter=Build   (wall-clock: UseRealTime)
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "replies/bilinear.h"
#include "replies/reply_table.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

const Scenario& paper() {
  static const Scenario s = load_scenario("paper");
  return s;
}

// range(0): threads; range(1): trigger level in millivolts.
void BM_BuildImageTable1m(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const double level = static_cast<double>(state.range(1)) / 1000.0;
  std::size_t entries = 0;
  for (auto _ : state) {
    const ReplyTable t = build_reply_table(paper(), {"image", level, 1.0, threads});
    entries += t.entries.size();
    benchmark::DoNotOptimize(t.entries.data());
  }
  state.counters["entries/s"] =
      benchmark::Counter(static_cast<double>(entries), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BuildImageTable1m)
    ->Args({1, 5})
    ->Args({2, 5})
    ->Args({2, 13})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_BilinearLookup(benchmark::State& state) {
  static const ReplyTable table = build_reply_table(paper(), {"exact", std::nan(""), 1.0, 2});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<std::pair<double, double>> positions(4096);
  for (auto& p : positions) p = {u(rng), u(rng)};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [x, y] = positions[i++ & 4095];
    benchmark::DoNotOptimize(interpolate_reply(table, i & 3, x, y));
  }
  state.counters["lookups/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BilinearLookup);

}  // namespace
}  // namespace lblcheck

BENCHMARK_MAIN();
