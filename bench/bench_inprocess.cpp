// In-process call overhead: a fix through the plugin ABI (InProcessClient:
// Ping -> lblcheck_ping -> table->fix -> lblcheck_fix -> FixOutcome) versus
// a direct C++ call of the same solver. Goal: under 100 ns added
// per fix. Compare BM_InProcessClientFix with BM_DirectReadAndSolve (the
// same validation and solve, without the ABI); BM_RawTableCall isolates the
// C call itself.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/straight_line_times.h"
#include "estimators/builtin_registry.h"
#include "estimators/range_measurements.h"
#include "estimators/reference_solver.h"
#include "transport/abi_convert.h"
#include "transport/estimator_client.h"

namespace {

using namespace lblcheck;

LblConfig paper_square() {
  LblConfig config;
  const double corners[4][2] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (int i = 0; i < 4; ++i)
    config.beacons.push_back({std::to_string(i + 1), Vec3(corners[i][0], corners[i][1], 10)});
  return config;
}

Ping exact_ping(const LblConfig& config, const Vec3& pos_end_m) {
  Ping ping;
  ping.twtt_s = straight_line_twtt_s(config, pos_end_m);
  ping.depth_m = pos_end_m.z();
  return ping;
}

const Vec3 kTruth(31.0, 64.0, 10.0);

void BM_DirectSolveOnly(benchmark::State& state) {
  const LblConfig config = paper_square();
  lblcheck_ping ping;
  to_abi_ping(exact_ping(config, kTruth), 4, ping);
  estimators::BeaconArray beacons;
  estimators::read_beacons(to_abi_config(config, {}), beacons);
  estimators::RangeSet ranges;
  std::string reason;
  estimators::read_ranges(beacons, ping, 1e5, ranges, reason);
  const estimators::ReferenceSettings settings;
  for (auto _ : state) {
    estimators::ReferenceSolution solution = estimators::solve_reference(ranges, settings);
    benchmark::DoNotOptimize(solution);
  }
}
BENCHMARK(BM_DirectSolveOnly);

void BM_DirectReadAndSolve(benchmark::State& state) {
  const LblConfig config = paper_square();
  lblcheck_ping ping;
  to_abi_ping(exact_ping(config, kTruth), 4, ping);
  estimators::BeaconArray beacons;
  estimators::read_beacons(to_abi_config(config, {}), beacons);
  const estimators::ReferenceSettings settings;
  for (auto _ : state) {
    estimators::RangeSet ranges;
    std::string reason;
    estimators::read_ranges(beacons, ping, settings.max_range_m, ranges, reason);
    estimators::ReferenceSolution solution = estimators::solve_reference(ranges, settings);
    benchmark::DoNotOptimize(solution);
  }
}
BENCHMARK(BM_DirectReadAndSolve);

void BM_RawTableCall(benchmark::State& state) {
  const LblConfig config = paper_square();
  const lblcheck_estimator_api* api = find_builtin("reference");
  const lblcheck_config packed = to_abi_config(config, {});
  char error[128];
  lblcheck_estimator* self = api->create(&packed, error, sizeof(error));
  lblcheck_ping ping;
  to_abi_ping(exact_ping(config, kTruth), 4, ping);
  lblcheck_fix fix{};
  fix.struct_size = sizeof(fix);
  for (auto _ : state) {
    benchmark::DoNotOptimize(api->fix(self, &ping, &fix));
    benchmark::ClobberMemory();
  }
  api->destroy(self);
}
BENCHMARK(BM_RawTableCall);

void BM_InProcessClientFix(benchmark::State& state) {
  const LblConfig config = paper_square();
  auto client = open_estimator("builtin:reference", {});
  client->configure(config);
  const Ping ping = exact_ping(config, kTruth);
  for (auto _ : state) {
    FixOutcome fix = client->fix(ping);
    benchmark::DoNotOptimize(fix);
  }
  if (std::fabs(position_or_nan(client->fix(ping)).x() - kTruth.x()) > 1e-6)
    state.SkipWithError("wrong fix");
}
BENCHMARK(BM_InProcessClientFix);

}  // namespace

BENCHMARK_MAIN();
