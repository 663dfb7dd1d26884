// Speed of the multilateration oracle (goal: <= 20 us per fix per core
// including the diagnostics). The paper's square (beacons at the corners of
// 100 m, 10 m deep), pings from a grid of vehicle positions with 1e-5 s timing
// noise, solved in turn. Run: build/bench/bench_multilateration
#include <benchmark/benchmark.h>

#include <random>

#include "oracle/multilateration.h"

namespace {

using lblcheck::LblConfig;
using lblcheck::OracleOptions;
using lblcheck::Ping;
using lblcheck::Vec3;

LblConfig paper_square() {
  LblConfig config;
  config.beacons = {
      {"1", {0, 0, 10}}, {"2", {100, 0, 10}}, {"3", {100, 100, 10}}, {"4", {0, 100, 10}}};
  config.sound_speed_mps = 1535.0;
  return config;
}

// 80 noisy pings over the square (deterministic seed) at depth 10 m; with
// late_s, one reply in turn is that much late (an outlier: the fit is then
// not consistent and the oracle's global search runs).
std::vector<Ping> grid_pings(const LblConfig& config, bool with_depth, double late_s = 0.0) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise_s(0.0, 1e-5);
  std::vector<Ping> pings;
  for (int ix = 0; ix < 10; ++ix) {
    for (int iy = 0; iy < 8; ++iy) {
      const Vec3 truth(5.0 + 10.0 * ix, 6.25 + 12.5 * iy, 10.0);
      Ping ping;
      for (const auto& b : config.beacons) {
        const double one_way_s = (truth - b.pos_end_m).norm() / config.sound_speed_mps;
        ping.twtt_s.push_back(2.0 * (one_way_s + noise_s(rng)));
      }
      if (late_s > 0.0) ping.twtt_s[pings.size() % ping.twtt_s.size()] += late_s;
      if (with_depth) ping.depth_m = truth.z();
      pings.push_back(ping);
    }
  }
  return pings;
}

void run(benchmark::State& state, const OracleOptions& options, bool with_depth,
         double late_s = 0.0, const LblConfig& config = paper_square()) {
  const std::vector<Ping> pings = grid_pings(config, with_depth, late_s);
  size_t i = 0;
  double ceres_iterations = 0.0;
  for (auto _ : state) {
    auto fix = lblcheck::solve_fix(config, pings[i], options);
    ceres_iterations += fix.iterations;
    benchmark::DoNotOptimize(fix);
    i = (i + 1) % pings.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ceres_iters"] =
      benchmark::Counter(ceres_iterations, benchmark::Counter::kAvgIterations);
}

void BM_FixDepthCeresCovariance(benchmark::State& state) {
  run(state, OracleOptions{}, true);
}

void BM_FixDepthAnalyticCovariance(benchmark::State& state) {
  OracleOptions options;
  options.covariance = lblcheck::CovarianceSource::kAnalytic;
  run(state, options, true);
}

void BM_FixDepthHuber(benchmark::State& state) {
  OracleOptions options;
  options.loss = lblcheck::RobustLoss::kHuber;
  run(state, options, true);
}

// No depth: the coplanar square is AMBIGUOUS, so both mirror starts are solved.
void BM_FixNoDepthAmbiguous(benchmark::State& state) {
  run(state, OracleOptions{}, false);
}

// One reply 20 ms late (15 m of range): the global search's worst common case.
void BM_FixDepthOneLateReply(benchmark::State& state) {
  run(state, OracleOptions{}, true, 0.02);
}

// Beacons at different depths: a unique 3-D fix without depth.
LblConfig tilted_square() {
  LblConfig config = paper_square();
  const double depths_m[] = {2.0, 18.0, 4.0, 15.0};
  for (int i = 0; i < 4; ++i) config.beacons[i].pos_end_m.z() = depths_m[i];
  return config;
}

void BM_FixNoDepthTilted(benchmark::State& state) {
  run(state, OracleOptions{}, false, 0.0, tilted_square());
}

void BM_FixNoDepthTiltedOneLateReply(benchmark::State& state) {
  run(state, OracleOptions{}, false, 0.02, tilted_square());
}

}  // namespace

BENCHMARK(BM_FixDepthCeresCovariance)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FixDepthAnalyticCovariance)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FixDepthHuber)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FixNoDepthAmbiguous)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FixDepthOneLateReply)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FixNoDepthTilted)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FixNoDepthTiltedOneLateReply)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
