// Fixes per second through the out-of-process transports on loopback
// (goal: >= 20,000/s each for isolated, exec and tcp), with
// builtin:reference served by lblcheck-plugin-host. "Batch" pipelines 1000
// pings per fix_batch() call; "OneByOne" waits for each fix before sending
// the next ping (round-trip bound). InProcess is the baseline.
//
//   build-*/bench/bench_transports --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "core/straight_line_times.h"
#include "transport/estimator_client.h"
#include "transport/out_of_process.h"
#include "transport/process_client.h"
#include "transport/wire_channel.h"

#ifdef LBLCHECK_BENCH_TEST_PLUGINS
#include "core/errors.h"
#include "lblcheck_test_plugins.h"
#endif

namespace lblcheck {
namespace {

constexpr size_t kBatchSize = 1000;

LblConfig square_config() {
  LblConfig config;
  const double corners[4][2] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (int i = 0; i < 4; ++i) {
    std::string id = "B";  // (+= rather than "B" + ...: dodges a GCC 12 -Wrestrict false alarm)
    id += std::to_string(i + 1);
    config.beacons.push_back(Beacon{id, Vec3(corners[i][0], corners[i][1], 10.0)});
  }
  config.sound_speed_mps = 1535.0;
  return config;
}

// Exact pings on a grid over the square, with the depth.
std::vector<Ping> grid_pings(const LblConfig& config, size_t count) {
  std::vector<Ping> pings;
  for (size_t i = 0; i < count; ++i) {
    const Vec3 truth(5.0 + static_cast<double>(i % 30) * 3.0,
                     5.0 + static_cast<double>(i / 30 % 30) * 3.0, 12.0);
    Ping ping;
    ping.t_s = static_cast<double>(i);
    ping.twtt_s = straight_line_twtt_s(config, truth);
    ping.depth_m = truth.z();
    pings.push_back(ping);
  }
  return pings;
}

// lblcheck-plugin-host --listen 127.0.0.1:0 builtin:reference, for tcp://.
class ListeningHost {
 public:
  ListeningHost() {
    process_ = std::make_unique<wire::ProcessLink>(
        std::vector<std::string>{find_plugin_host(), "--listen", "127.0.0.1:0",
                                 "builtin:reference"},
        "listening plugin host", false);
    wire::WireChannel channel(process_->read_fd(), process_->write_fd(), false);
    std::string_view line;
    channel.next_line(wire::Clock::now() + std::chrono::seconds(20), &line);
    const std::string prefix = "listening on 127.0.0.1:";
    url_ = "tcp://127.0.0.1:" + std::string(line.substr(prefix.size()));
  }
  const std::string& url() const { return url_; }

 private:
  std::unique_ptr<wire::ProcessLink> process_;
  std::string url_;
};

std::unique_ptr<EstimatorClient> open_for(const std::string& transport) {
  if (transport == "isolated") {
    return open_isolated_plugin("builtin:reference", {});
  }
  if (transport == "exec") {
    return open_estimator("exec:" + find_plugin_host() + " builtin:reference", {});
  }
  if (transport == "tcp") {
    static ListeningHost host;
    return open_estimator(host.url(), {});
  }
  return open_estimator("builtin:reference", {});
}

void run_batch(benchmark::State& state, const std::string& transport) {
  const LblConfig config = square_config();
  const std::vector<Ping> pings = grid_pings(config, kBatchSize);
  auto client = open_for(transport);
  client->configure(config);
  size_t ok = 0;
  for (auto _ : state) {
    const std::vector<FixOutcome> fixes = client->fix_batch(pings);
    ok += static_cast<size_t>(fixes.back().kind == FixKind::kOk);
  }
  if (ok != static_cast<size_t>(state.iterations())) {
    state.SkipWithError("a fix failed");
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kBatchSize));
}

void run_one_by_one(benchmark::State& state, const std::string& transport) {
  const LblConfig config = square_config();
  const std::vector<Ping> pings = grid_pings(config, kBatchSize);
  auto client = open_for(transport);
  client->configure(config);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(client->fix(pings[i++ % pings.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_InProcess_OneByOne(benchmark::State& s) {
  run_one_by_one(s, "in-process");
}
void BM_Isolated_Batch(benchmark::State& s) {
  run_batch(s, "isolated");
}
void BM_Exec_Batch(benchmark::State& s) {
  run_batch(s, "exec");
}
void BM_Tcp_Batch(benchmark::State& s) {
  run_batch(s, "tcp");
}
void BM_Isolated_OneByOne(benchmark::State& s) {
  run_one_by_one(s, "isolated");
}
void BM_Exec_OneByOne(benchmark::State& s) {
  run_one_by_one(s, "exec");
}
void BM_Tcp_OneByOne(benchmark::State& s) {
  run_one_by_one(s, "tcp");
}

#ifdef LBLCHECK_BENCH_TEST_PLUGINS
// What a crash costs: the planted crash_in_create_5plus segfaults in create()
// for 5 beacons; every configure() then starts a fresh plugin host (process
// start, handshake, CONFIG), sees it die and reaps it.
void BM_Isolated_CrashInCreate(benchmark::State& state) {
  LblConfig config = square_config();
  config.beacons.push_back(Beacon{"B5", Vec3(50.0, -20.0, 10.0)});
  auto client = open_isolated_plugin(test_plugins::kCrashInCreate5plus, {});
  size_t crashed = 0;
  for (auto _ : state) {
    try {
      client->configure(config);
    } catch (const EstimatorSetupFailure& e) {
      crashed += e.kind() == EstimatorSetupFailure::Kind::kCrashed ? 1 : 0;
    }
  }
  if (crashed != static_cast<size_t>(state.iterations())) state.SkipWithError("no crash");
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Isolated_CrashInCreate)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

// Wall-clock rates (UseRealTime): the work happens in two processes, so the
// harness thread's CPU time alone would overstate them.
BENCHMARK(BM_InProcess_OneByOne)->UseRealTime();
BENCHMARK(BM_Isolated_Batch)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Exec_Batch)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Tcp_Batch)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Isolated_OneByOne)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Exec_OneByOne)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Tcp_OneByOne)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace lblcheck

BENCHMARK_MAIN();
