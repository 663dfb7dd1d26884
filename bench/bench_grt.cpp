// Speed of Gaussian ray tracing. Goals, measured here and never
// asserted in tests: the whole Figure 6 evaluation (80 receivers x 4
// beacons, full signals of both models) under 1 s on 2 cores; a GRT
// reply-time table at 1 m over the paper's square (101 x 101 x 4, trigger
// detection included) under 1.5 s. Also rays traced per second.
//   bench_grt --benchmark_filter=Figure6   (times are wall-clock: UseRealTime)
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "acoustics/grt_model.h"
#include "acoustics/grt_parallel.h"
#include "acoustics/ray_fan.h"
#include "acoustics/ray_trace.h"
#include "replies/model_comparison.h"

namespace lblcheck {
namespace {

std::vector<Beacon> beacons() {
  return {{"B1", Vec3(0, 0, 10)},
          {"B2", Vec3(100, 0, 10)},
          {"B3", Vec3(100, 100, 10)},
          {"B4", Vec3(0, 100, 10)}};
}

Waveguide water_for(int profile) {
  Waveguide w;  // 0: the paper's 1535 m/s; 1: a three-sample gradient profile
  if (profile == 1) {
    w.sound_speed.depth_m = {0.0, 8.0, 20.0};
    w.sound_speed.speed_mps = {1500.0, 1497.0, 1505.0};
  }
  return w;
}

// The symmetric path: one ray per fan row (180 for the paper's 1 degree).
void BM_TraceRowFan(benchmark::State& state) {
  const Waveguide w = water_for(static_cast<int>(state.range(0)));
  size_t rays = 0;
  for (auto _ : state) {
    const GrtModel model(w, Vec3(0, 0, 10), 150.0, GrtOptions{});
    rays += model.row_rays().size();
    benchmark::DoNotOptimize(model.row_rays().data());
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TraceRowFan)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The general path's tracing: every ray of the 3-D fan (64,800) on its own.
void BM_TraceFullFan(benchmark::State& state) {
  const LayeredWater w = make_layered_water(water_for(static_cast<int>(state.range(0))));
  const RayFan fan = make_fan(FanKind::kUniform, GrtOptions{}.spacing_rad());
  RayLimits limits;
  limits.max_reflections = 11;
  limits.max_range_m = 175.0;
  size_t rays = 0;
  for (auto _ : state) {
    for (const FanRow& row : fan.rows) {
      for (int m = 0; m < row.azimuth_count; ++m) {
        const RayPath ray = trace_ray(w, 10.0, row.declination_rad, limits);
        benchmark::DoNotOptimize(ray.nodes.data());
        ++rays;
      }
    }
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TraceFullFan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Figure 6: 320 pairs, both models' full signals; Arg = threads.
void BM_Figure6(benchmark::State& state) {
  ModelComparisonSetup s;
  s.beacons = beacons();
  for (int ix = 0; ix < 10; ++ix)
    for (int iy = 0; iy < 8; ++iy)
      s.receivers_end_m.push_back(Vec3(5 + 10 * ix, 6.25 + 12.5 * iy, 10));
  s.threads = static_cast<int>(state.range(0));
  s.grt.fan = state.range(1) == 0 ? FanKind::kUniform : FanKind::kEqualSolidAngle;
  for (auto _ : state) benchmark::DoNotOptimize(compare_models(s).data());
}
BENCHMARK(BM_Figure6)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// A reply-time table at 1 m over the square: 101 x 101 receivers x 4
// beacons, one trigger level; the fans are traced inside the timing.
void BM_ReplyTable(benchmark::State& state) {
  const Waveguide w = water_for(static_cast<int>(state.range(1)));
  const ToneBurst tone;
  const std::vector<Beacon> b = beacons();
  std::vector<double> out(101 * 101 * 4);
  for (auto _ : state) {
    std::vector<std::unique_ptr<GrtModel>> models;
    for (const Beacon& beacon : b)
      models.push_back(std::make_unique<GrtModel>(w, beacon.pos_end_m, 142.0, GrtOptions{}));
    parallel_for(out.size(), static_cast<int>(state.range(0)), [&](size_t i) {
      const size_t beacon = i % 4, p = i / 4;
      const Vec3 rx(static_cast<double>(p / 101), static_cast<double>(p % 101), 10.0);
      if ((rx - b[beacon].pos_end_m).norm() < 1e-9) {
        out[i] = 0.0;  // on the beacon: nothing to model
        return;
      }
      out[i] = models[beacon]->trigger(rx, tone, 0.005).time_s;
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(out.size() * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReplyTable)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lblcheck

BENCHMARK_MAIN();
