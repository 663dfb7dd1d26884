// Speed of the reply time at a trigger level for one beacon-receiver pair
// (image-method arrivals + trigger detection), the goal being at
// least 1,000,000 pairs per second on one core. Run by hand:
//   build/bench/bench_image_method --benchmark_filter=ReplyTime
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "acoustics/image_method.h"
#include "acoustics/signal.h"

namespace lblcheck {
namespace {

struct Pair {
  Vec3 beacon_end_m, receiver_end_m;
};

// The paper's layout: beacons at the corners of the 100 x 100 m square and a
// cell-centred 10 x 8 receiver grid, everything at mid-water (10 m).
std::vector<Pair> paper_pairs() {
  const Vec3 beacons[] = {{0, 0, 10}, {100, 0, 10}, {100, 100, 10}, {0, 100, 10}};
  std::vector<Pair> pairs;
  for (const Vec3& b : beacons) {
    for (int ix = 0; ix < 10; ++ix) {
      for (int iy = 0; iy < 8; ++iy) {
        pairs.push_back({b, Vec3(5 + 10 * ix, 6.25 + 12.5 * iy, 10)});
      }
    }
  }
  return pairs;
}

// Any depths: later arrivals often overlap the direct one, so the general
// scan runs more often.
std::vector<Pair> random_depth_pairs() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> xy(0, 100), z(0.5, 19.5);
  std::vector<Pair> pairs(1024);
  for (Pair& p : pairs) {
    p.beacon_end_m = Vec3(xy(rng), xy(rng), z(rng));
    p.receiver_end_m = Vec3(xy(rng), xy(rng), z(rng));
  }
  return pairs;
}

void run_reply_times(benchmark::State& state, const std::vector<Pair>& pairs) {
  const Waveguide water;
  const ToneBurst tone;
  const double level = static_cast<double>(state.range(0)) * 1e-4;
  Arrivals arrivals;
  size_t i = 0;
  int replies = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i];
    i = (i + 1 == pairs.size()) ? 0 : i + 1;
    image_arrivals_into(water, p.beacon_end_m, p.receiver_end_m, 10, arrivals);
    const TriggerResult r = detect_trigger(arrivals, tone, level);
    replies += r.replied;
    benchmark::DoNotOptimize(r.time_s);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["reply_fraction"] =
      benchmark::Counter(replies, benchmark::Counter::kAvgIterations);
}

// Arg: trigger level in units of 1e-4 V (50 = the paper's 0.005, 130 = 0.013).
void BM_ReplyTime_PaperGrid(benchmark::State& state) {
  run_reply_times(state, paper_pairs());
}
BENCHMARK(BM_ReplyTime_PaperGrid)->Arg(50)->Arg(100)->Arg(130);

void BM_ReplyTime_RandomDepths(benchmark::State& state) {
  run_reply_times(state, random_depth_pairs());
}
BENCHMARK(BM_ReplyTime_RandomDepths)->Arg(50)->Arg(130);

void BM_ImageArrivals(benchmark::State& state) {
  const Waveguide water;
  const auto pairs = paper_pairs();
  Arrivals arrivals;
  size_t i = 0;
  for (auto _ : state) {
    image_arrivals_into(water, pairs[i].beacon_end_m, pairs[i].receiver_end_m,
                        static_cast<int>(state.range(0)), arrivals);
    i = (i + 1 == pairs.size()) ? 0 : i + 1;
    benchmark::DoNotOptimize(arrivals.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ImageArrivals)->Arg(10)->Arg(100);

// Trigger detection alone on precomputed arrival lists (level 0.005), with
// and without the lone-first-arrival fast path.
template <TriggerResult (*Detect)(const Arrivals&, const ToneBurst&, double)>
void BM_DetectTrigger_PaperGrid(benchmark::State& state) {
  const Waveguide water;
  const ToneBurst tone;
  std::vector<Arrivals> lists;
  for (const Pair& p : paper_pairs()) {
    lists.push_back(image_arrivals(water, p.beacon_end_m, p.receiver_end_m, 10));
  }
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Detect(lists[i], tone, 0.005).time_s);
    i = (i + 1 == lists.size()) ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DetectTrigger_PaperGrid<detect_trigger>)->Name("BM_DetectTrigger_PaperGrid");
BENCHMARK(BM_DetectTrigger_PaperGrid<detect_trigger_by_scan>)
    ->Name("BM_DetectTriggerByScan_PaperGrid");

// A GRT-sized list: Arg contributions per eigen-ray, scattered +-30 us.
void BM_DetectTrigger_ManyArrivals(benchmark::State& state) {
  const Waveguide water;
  const ToneBurst tone;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-3e-5, 3e-5), weight(0, 2);
  Arrivals many;
  const int per_ray = static_cast<int>(state.range(0));
  for (const Arrival& e : image_arrivals(water, Vec3(0, 0, 10), Vec3(70, 40, 10), 10)) {
    for (int k = 0; k < per_ray; ++k) {
      Arrival a = e;
      a.time_s += jitter(rng);
      a.amplitude *= weight(rng) / per_ray;
      many.push_back(a);
    }
  }
  std::shuffle(many.begin(), many.end(), rng);
  for (auto _ : state) {
    benchmark::DoNotOptimize(detect_trigger(many, tone, 0.005).time_s);
  }
  state.counters["arrivals"] = static_cast<double>(many.size());
}
BENCHMARK(BM_DetectTrigger_ManyArrivals)->Arg(100)->Arg(1000);

}  // namespace
}  // namespace lblcheck

BENCHMARK_MAIN();
