// The resource meter: latency order statistics, deadline misses, and a
// resident-memory growth rate that finds a steady leak but not a single
// allocation; and every client fills FixOutcome::latency_s, and the clients
// whose estimator is a child process report its resident memory.
#include <gtest/gtest.h>

#include <cmath>

#include "lblcheck_test_plugins.h"
#include "lblcheck/conformance/battery.h"
#include "tests/transport/transport_test_support.h"
#include "transport/metered_client.h"
#include "transport/internal/resident_memory.h"
#include "transport/resource_meter.h"

#include <unistd.h>

namespace lblcheck {
namespace {

ResourceSummary summary_of(const ResourceMeter& meter, const ResourceLimits& limits = {}) {
  const ResourceMeter* meters[] = {&meter};
  return summarize_resources(meters, limits);
}

// `fixes` fixes of 1 ms each; memory after fix i is bytes(i), sampled as the
// MeteredClient samples it.
template <typename Bytes>
ResourceMeter metered_run(int64_t fixes, Bytes bytes) {
  ResourceMeter m;
  for (int64_t i = 1; i <= fixes; ++i) {
    m.record_fix(1e-3);
    if (m.rss_sample_due()) m.add_rss_sample(bytes(i));
  }
  return m;
}

TEST(ResourceMeter, NearestRankLatencyStatisticsAndDeadlineMisses) {
  ResourceMeter m;
  for (int i = 100; i >= 1; --i) m.record_fix(i * 1e-3);  // 1..100 ms, recorded in any order
  m.record_fix(std::nan(""));                             // a crash: not timed
  ResourceLimits limits;
  limits.fix_deadline_ms = 95.0;
  const ResourceSummary s = summary_of(m, limits);
  EXPECT_EQ(s.fixes, 101);
  EXPECT_EQ(s.timed_fixes, 100);
  EXPECT_DOUBLE_EQ(s.latency_median_ms, 50.0);
  EXPECT_DOUBLE_EQ(s.latency_p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(s.latency_max_ms, 100.0);
  EXPECT_EQ(s.deadline_misses, 5);
  const auto failures = judge_resources(s, limits);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].signature, "resources/DEADLINE_MISS");
  EXPECT_NE(failures[0].detail.find("5 of 100 fixes"), std::string::npos) << failures[0].detail;
  // No deadline: measured, never a verdict.
  EXPECT_TRUE(judge_resources(summary_of(m), {}).empty());
}

TEST(ResourceMeter, ASteadyLeakIsALeak) {
  const ResourceMeter m = metered_run(4000, [](int64_t i) { return 50'000'000 + 8192 * i; });
  const ResourceSummary s = summary_of(m);
  EXPECT_TRUE(s.leak_judged) << s.leak_not_judged_why;
  EXPECT_NEAR(s.rss_growth_bytes_per_fix, 8192.0, 1.0);
  ASSERT_EQ(judge_resources(s, {}).size(), 1u);
  EXPECT_EQ(judge_resources(s, {}).front().signature, "resources/LEAK");
}

TEST(ResourceMeter, OneLargeAllocationIsNotALeak) {
  // 64 MiB allocated once, mid-run, and kept (a cache); and a 200 MiB spike
  // freed at once: neither is growth per fix.
  const ResourceMeter step =
      metered_run(4000, [](int64_t i) { return 50'000'000 + (i > 2000 ? (64 << 20) : 0); });
  EXPECT_TRUE(judge_resources(summary_of(step), {}).empty())
      << summary_of(step).rss_growth_bytes_per_fix;
  const ResourceMeter spike =
      metered_run(4000, [](int64_t i) { return 50'000'000 + (i == 3012 ? (200 << 20) : 0); });
  EXPECT_TRUE(judge_resources(summary_of(spike), {}).empty());
}

TEST(ResourceMeter, ARestartedProcessIsANewSeries) {
  // Leak-free, but every restart starts low again and climbs to its plateau.
  ResourceMeter m;
  for (int64_t i = 1; i <= 6000; ++i) {
    m.record_fix(1e-3);
    if (i % 1500 == 0) m.process_restarted();
    if (m.rss_sample_due()) m.add_rss_sample(40'000'000);
  }
  const ResourceSummary s = summary_of(m);
  EXPECT_NEAR(s.rss_growth_bytes_per_fix, 0.0, 1e-9);
  EXPECT_TRUE(judge_resources(s, {}).empty());
}

TEST(ResourceMeter, TooFewFixesOrTooLittleGrowthIsNotJudgedALeak) {
  const ResourceMeter short_run = metered_run(1000, [](int64_t i) { return 8192 * i; });
  EXPECT_FALSE(summary_of(short_run).leak_judged);
  EXPECT_TRUE(judge_resources(summary_of(short_run), {}).empty());
  // 1.5 KiB per fix over 2000 fixes is 3 MiB: below the 4 MiB floor.
  const ResourceMeter small = metered_run(2100, [](int64_t i) { return 1536 * i; });
  EXPECT_TRUE(summary_of(small).leak_judged);
  EXPECT_TRUE(judge_resources(summary_of(small), {}).empty());
  ResourceMeter in_process;
  for (int i = 0; i < 5000; ++i) in_process.record_fix(1e-4);
  EXPECT_FALSE(summary_of(in_process).rss_measured);
  EXPECT_FALSE(summary_of(in_process).leak_judged);
}

TEST(ResourceMeter, WorkersAreSummedDeterministically) {
  const ResourceMeter a = metered_run(3000, [](int64_t i) { return 10'000'000 + 4096 * i; });
  const ResourceMeter b = metered_run(3000, [](int64_t) { return 10'000'000; });
  const ResourceMeter* ab[] = {&a, &b};
  const ResourceMeter* ba[] = {&b, &a};
  const ResourceSummary s1 = summarize_resources(ab, {}), s2 = summarize_resources(ba, {});
  EXPECT_EQ(s1.fixes, 6000);
  EXPECT_NEAR(s1.rss_growth_bytes_per_fix, 2048.0, 1.0);  // the two processes together
  EXPECT_DOUBLE_EQ(s1.rss_growth_bytes_per_fix, s2.rss_growth_bytes_per_fix);
  EXPECT_DOUBLE_EQ(s1.latency_p99_ms, s2.latency_p99_ms);
}

TEST(ResidentMemory, OfThisProcessAndOfNone) {
  const auto self = resident_bytes_of(getpid());
  ASSERT_TRUE(self.has_value());
  EXPECT_GT(*self, 0);
  EXPECT_FALSE(resident_bytes_of(-1).has_value());
}

TEST(ClientResources, EveryTransportTimesItsFixesAndChildProcessesReportMemory) {
  const LblConfig config = conformance::standard_config();
  const Ping ping = conformance::exact_ping(config, Vec3(30, 40, 10));
  struct Case {
    std::string spec;
    bool in_process;
    bool has_memory;
  };
  const std::string plugin = test_plugins::kReferencePlugin;
  const transport_test::ListeningHost peer("builtin:reference");  // tcp://: not our process
  for (const Case& c :
       {Case{"builtin:reference", false, false}, Case{plugin, true, false},
        Case{peer.url(), false, false}, Case{plugin, false, true},
        Case{"exec:" + transport_test::kPluginHost + " builtin:reference", false, true}}) {
    EstimatorOptions options = transport_test::options_with_timeout(5.0);
    options.in_process = c.in_process;
    auto client = std::make_unique<MeteredClient>(open_estimator(c.spec, options));
    client->configure(config);
    const FixOutcome one = client->fix(ping);
    EXPECT_EQ(one.kind, FixKind::kOk) << c.spec << ": " << one.reason;
    EXPECT_TRUE(std::isfinite(one.latency_s) && one.latency_s >= 0.0) << c.spec;
    const std::vector<Ping> pings(5, ping);
    for (const FixOutcome& f : client->fix_batch(pings)) {
      EXPECT_TRUE(std::isfinite(f.latency_s) && f.latency_s >= 0.0) << c.spec;
    }
    EXPECT_EQ(client->resident_bytes().has_value(), c.has_memory) << c.spec;
    if (c.has_memory) {
      EXPECT_GT(*client->resident_bytes(), 1 << 20) << c.spec;
    }
    EXPECT_EQ(client->meter().fixes(), 6) << c.spec;
  }
}

// exec: runs /bin/sh -c COMMAND, and a shell need not exec its command (dash
// does not): the estimator is the shell's child, and its memory is counted.
TEST(ClientResources, AnExecEstimatorsLeakIsMeasuredThroughItsShell) {
  const LblConfig config = conformance::standard_config();
  const Ping ping = conformance::exact_ping(config, Vec3(30, 40, 10));
  auto client = std::make_unique<MeteredClient>(
      open_estimator("exec:" + transport_test::kPluginHost + " " + test_plugins::kLeakPerFix,
                     transport_test::options_with_timeout(5.0)));
  client->configure(config);
  for (int i = 0; i < 2500; ++i) ASSERT_EQ(client->fix(ping).kind, FixKind::kOk);
  client->sample_now();
  const ResourceSummary s = summary_of(client->meter());
  EXPECT_GT(s.rss_growth_bytes_per_fix, 4096.0);  // 8 KiB planted per fix
  ASSERT_EQ(judge_resources(s, {}).size(), 1u);
  EXPECT_EQ(judge_resources(s, {}).front().verdict, "LEAK");
}

}  // namespace
}  // namespace lblcheck
