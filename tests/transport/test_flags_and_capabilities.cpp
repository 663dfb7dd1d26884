// The fix flags, the used beacons and the declared capabilities are the same
// whatever the transport: builtin:reference in process, as a dlopen'ed
// plugin, isolated in lblcheck-plugin-host, run by exec: and served over
// tcp://. A plugin built against the previous header (no flags, no
// capabilities) still works and says nothing; a version-1 wire peer still
// works and says nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/in_process_options.h"
#include "tests/transport/transport_test_support.h"
#include "transport/out_of_process.h"
#include "transport/wire_client.h"

namespace lblcheck::transport_test {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

struct Case {
  const char* name;
  LblConfig config;
  Ping ping;
  uint32_t flags;
  uint32_t used_beacons;
};

// An exact ping: nothing to flag, every reply used.
Case exact_case() {
  const LblConfig config = standard_config();
  return {"exact", config, exact_ping(config, Vec3(30, 60, 10)), 0u, 0b1111u};
}

// Five beacons, beacon 3's reply 10 ms late (7.7 m too long): the reference
// leaves it out and says so.
Case late_reply_case() {
  LblConfig config = standard_config();
  config.beacons.push_back(Beacon{"B5", Vec3(50, 130, 10)});
  Ping ping = exact_ping(config, Vec3(40, 55, 10));
  ping.twtt_s[2] += 0.010;
  return {"late reply", config, ping, kFlagOutlier, 0b11011u};
}

// Coplanar beacons at 50 m, no depth, no prior: the vehicle at 20 m and its
// mirror at 80 m fit the replies equally; the reference takes the shallower
// root by convention and says the fix is ambiguous.
Case coplanar_case() {
  LblConfig config = standard_config();
  for (Beacon& b : config.beacons) {
    b.pos_end_m.z() = 50;
  }
  return {"coplanar without depth", config, exact_ping(config, Vec3(40, 55, 20), false),
          kFlagAmbiguous, 0b1111u};
}

std::vector<Case> cases() {
  return {exact_case(), late_reply_case(), coplanar_case()};
}

using test_support::in_process;

void expect_capabilities_of_the_reference(const EstimatorCapabilities& caps,
                                          const std::string& where) {
  EXPECT_TRUE(caps.declared) << where;
  EXPECT_TRUE(caps.stateless) << where;
  EXPECT_TRUE(caps.uses_prior) << where;
  EXPECT_TRUE(caps.covariance) << where;
  EXPECT_TRUE(caps.no_depth) << where;
  EXPECT_TRUE(caps.flags) << where;
  EXPECT_EQ(caps.max_beacons, 16) << where;
}

TEST(FlagsAndCapabilities, TheReferenceRaisesTheDocumentedFlags) {
  auto client = open_estimator("builtin:reference", EstimatorOptions{});
  for (const Case& c : cases()) {
    client->configure(c.config);
    const FixOutcome fix = client->fix(c.ping);
    ASSERT_EQ(fix.kind, FixKind::kOk) << c.name << ": " << fix.reason;
    EXPECT_EQ(fix.flags, c.flags) << c.name << ": " << flags_to_string(fix.flags);
    EXPECT_EQ(fix.used_beacons, c.used_beacons) << c.name;
  }
  expect_capabilities_of_the_reference(client->capabilities(), "builtin:reference");
}

TEST(FlagsAndCapabilities, EveryTransportGivesTheSameFlagsUsedBeaconsAndCapabilities) {
  const EstimatorOptions options = options_with_timeout(5.0);
  ListeningHost host("builtin:reference");
  std::vector<std::pair<std::string, std::unique_ptr<EstimatorClient>>> clients;
  clients.emplace_back("builtin", open_estimator("builtin:reference", options));
  clients.emplace_back("dlopen plugin",
                       open_estimator(test_plugins::kReferencePlugin, in_process()));
  clients.emplace_back("isolated plugin", open_estimator(test_plugins::kReferencePlugin, options));
  clients.emplace_back("isolated builtin", open_isolated_plugin("builtin:reference", options));
  clients.emplace_back("exec",
                       open_estimator("exec:" + kPluginHost + " builtin:reference", options));
  clients.emplace_back("tcp", open_estimator(host.url(), options));
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    clients[0].second->configure(c.config);
    const FixOutcome expected = clients[0].second->fix(c.ping);
    EXPECT_EQ(expected.flags, c.flags);
    EXPECT_EQ(expected.used_beacons, c.used_beacons);
    for (auto& [name, client] : clients) {
      client->configure(c.config);
      const FixOutcome single = client->fix(c.ping);
      EXPECT_TRUE(same_outcome(expected, single)) << name;
      // The harness measures every fix's wall time, whatever the transport.
      EXPECT_TRUE(std::isfinite(single.latency_s) && single.latency_s >= 0) << name;
      const std::vector<FixOutcome> batch = client->fix_batch(std::vector<Ping>(3, c.ping));
      for (const FixOutcome& fix : batch) {
        EXPECT_TRUE(same_outcome(expected, fix)) << name << " (batch)";
        EXPECT_TRUE(std::isfinite(fix.latency_s) && fix.latency_s >= 0) << name << " (batch)";
      }
    }
  }
  const EstimatorCapabilities builtin = clients[0].second->capabilities();
  for (auto& [name, client] : clients) {
    expect_capabilities_of_the_reference(client->capabilities(), name);
    EXPECT_EQ(client->capabilities().describe(), builtin.describe()) << name;
  }
}

TEST(FlagsAndCapabilities, ThePaperLikeEstimatorDeclaresOnlyThatItIsStateless) {
  auto client = open_isolated_plugin("builtin:paper-like", options_with_timeout(5.0));
  client->configure(standard_config());
  const EstimatorCapabilities caps = client->capabilities();
  EXPECT_TRUE(caps.declared);
  EXPECT_TRUE(caps.stateless);
  EXPECT_FALSE(caps.uses_prior || caps.covariance || caps.no_depth || caps.flags)
      << caps.describe();
}

// Stands for a plugin compiled against the previous header: it loads and
// fixes, says nothing about flags or beacons, and declares nothing, whether
// isolated or in process.
TEST(FlagsAndCapabilities, APluginBuiltAgainstThePreviousHeaderWorksAndSaysNothing) {
  auto reference = open_estimator("builtin:reference", EstimatorOptions{});
  for (const bool isolated : {false, true}) {
    SCOPED_TRACE(isolated ? "isolated" : "in process");
    auto old = open_estimator(test_plugins::kAbiOldHeader,
                              isolated ? options_with_timeout(5.0) : in_process());
    for (const Case& c : cases()) {
      SCOPED_TRACE(c.name);
      old->configure(c.config);
      reference->configure(c.config);
      const FixOutcome fix = old->fix(c.ping);
      const FixOutcome expected = reference->fix(c.ping);
      ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
      EXPECT_EQ(fix.pos_end_m, expected.pos_end_m);
      EXPECT_EQ(fix.reason, expected.reason);
      EXPECT_EQ(fix.flags, 0u);
      EXPECT_EQ(fix.used_beacons, 0u) << "not reported";
    }
    const EstimatorCapabilities caps = old->capabilities();
    EXPECT_FALSE(caps.declared) << caps.describe();
    EXPECT_EQ(caps.describe(), "none declared");
    EXPECT_EQ(caps.max_beacons, 16);
  }
}

// The example vehicle client speaks version 1 only: it refuses HELLO 2 and
// exits, so the harness starts it again and speaks version 1.
TEST(FlagsAndCapabilities, AVersion1PeerIsSpokenToInVersion1) {
  auto client =
      open_estimator("exec:" + kExampleVehicleClient + " --stdio", options_with_timeout(5.0));
  auto* wire_client = dynamic_cast<wire::WireClient*>(client.get());
  ASSERT_NE(wire_client, nullptr);
  EXPECT_EQ(wire_client->protocol_version(), 1u);
  EXPECT_EQ(wire_client->links_opened(), 2u) << "one refusal of version 2, then version 1";
  const Case c = exact_case();
  client->configure(c.config);
  const FixOutcome fix = client->fix(c.ping);
  ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  EXPECT_LT((position_or_nan(fix) - Vec3(30, 60, 10)).norm(), 1e-6);
  EXPECT_EQ(fix.flags, 0u);
  EXPECT_EQ(client->capabilities().describe(), "none declared");
  // A restart after a crash goes straight to version 1.
  const uint64_t before = wire_client->links_opened();
  Ping bad = c.ping;
  bad.twtt_s.pop_back();  // refused on this side, not a restart
  EXPECT_EQ(client->fix(bad).kind, FixKind::kInvalidInput);
  EXPECT_EQ(wire_client->links_opened(), before);
}

TEST(FlagsAndCapabilities, ThePluginHostSpeaksVersion3) {
  auto client = open_isolated_plugin("builtin:reference", options_with_timeout(5.0));
  auto* wire_client = dynamic_cast<wire::WireClient*>(client.get());
  ASSERT_NE(wire_client, nullptr);
  EXPECT_EQ(wire_client->protocol_version(), 3u);
  EXPECT_EQ(wire_client->links_opened(), 1u);
}

// The timing sigma reaches the estimator over the wire: the reference's
// covariance scales with it (range sigma = timing sigma x sound speed).
TEST(FlagsAndCapabilities, TheTimingSigmaSetsTheReferenceCovarianceOverEveryTransport) {
  LblConfig config = standard_config();
  const Ping ping = exact_ping(config, Vec3(30, 60, 10));
  auto builtin = open_estimator("builtin:reference", EstimatorOptions{});
  builtin->configure(config);
  const FixOutcome default_sigma = builtin->fix(ping);
  config.timing_sigma_s = 2.0 * 0.015 / config.sound_speed_mps;  // twice the default range sigma
  builtin->configure(config);
  const FixOutcome stated = builtin->fix(ping);
  ASSERT_TRUE(default_sigma.covariance_m2 && stated.covariance_m2);
  EXPECT_NEAR((*stated.covariance_m2)(0, 0), 4.0 * (*default_sigma.covariance_m2)(0, 0),
              1e-12 * (*stated.covariance_m2)(0, 0));
  auto isolated = open_isolated_plugin("builtin:reference", options_with_timeout(5.0));
  isolated->configure(config);
  EXPECT_TRUE(same_outcome(stated, isolated->fix(ping)));
  // An explicit range_sigma_m wins over the stated timing sigma.
  EstimatorOptions explicit_sigma;
  explicit_sigma.options["range_sigma_m"] = "0.015";
  auto overridden = open_estimator("builtin:reference", explicit_sigma);
  overridden->configure(config);
  EXPECT_TRUE(same_outcome(default_sigma, overridden->fix(ping)));
}

// A refused configuration is an answer, not a failure of the host: the same
// host process serves the next CONFIG (it used to be restarted every time).
TEST(FlagsAndCapabilities, ARefusedConfigurationDoesNotRestartTheHost) {
  auto client = open_isolated_plugin("builtin:reference", options_with_timeout(5.0));
  auto* wire_client = dynamic_cast<wire::WireClient*>(client.get());
  ASSERT_NE(wire_client, nullptr);
  const int pid = wire_client->peer_process_id();
  ASSERT_GT(pid, 0);
  LblConfig refused = standard_config();
  refused.beacons[1].pos_end_m.x() = std::nan("");
  for (int i = 0; i < 200; ++i) {
    EXPECT_THROW(client->configure(refused), SetupError);
  }
  EXPECT_EQ(wire_client->peer_process_id(), pid);
  EXPECT_EQ(wire_client->links_opened(), 1u);
  const Case c = exact_case();
  client->configure(c.config);
  EXPECT_EQ(client->fix(c.ping).kind, FixKind::kOk);
  EXPECT_EQ(wire_client->peer_process_id(), pid);
  ASSERT_TRUE(client->resident_bytes().has_value());
  EXPECT_GT(*client->resident_bytes(), 0);
}

// `--estimator libX.so`: a relative path without "./" names that file (not
// a library to search for on the loader's path), in process and isolated.
TEST(FlagsAndCapabilities, ARelativePluginPathWithoutDotSlashLoadsThatFile) {
  const std::filesystem::path plugin(test_plugins::kReferencePlugin);
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(plugin.parent_path());
  const std::string name = plugin.filename().string();
  ASSERT_EQ(name.find('/'), std::string::npos);
  std::string failure;
  for (const bool isolated : {false, true}) {
    try {
      auto client = open_estimator(name, isolated ? options_with_timeout(5.0) : in_process());
      const Case c = exact_case();
      client->configure(c.config);
      if (client->fix(c.ping).kind != FixKind::kOk) failure += name + " gave no fix; ";
    } catch (const std::exception& e) {
      failure += e.what();
    }
  }
  std::filesystem::current_path(before);
  EXPECT_EQ(failure, "");
}

}  // namespace
}  // namespace lblcheck::transport_test
