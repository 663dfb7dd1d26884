// Every transport gives bit-identical fixes for the same pings: builtin and
// plugin estimators in-process, isolated in lblcheck-plugin-host, run by
// exec:, and served over tcp:// by a listening plugin host; one fix at a
// time and in pipelined batches.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "lblcheck_test_plugins.h"
#include "lblcheck/conformance/gtest.h"
#include "lblcheck/conformance/battery.h"
#include "tests/transport/transport_test_support.h"
#include "transport/out_of_process.h"

namespace lblcheck::transport_test {
namespace {

std::vector<FixOutcome> run_one_by_one(EstimatorClient& client, const std::vector<Ping>& pings) {
  std::vector<FixOutcome> out;
  out.reserve(pings.size());
  for (const Ping& ping : pings) {
    out.push_back(client.fix(ping));
  }
  return out;
}

// Runs the pings through `client` one by one, as a batch, and after a reset,
// and compares everything with the in-process answers.
void expect_same_as(const std::vector<FixOutcome>& expected, EstimatorClient& client,
                    const LblConfig& config, const std::vector<Ping>& pings) {
  client.configure(config);
  const std::vector<FixOutcome> single = run_one_by_one(client, pings);
  const std::vector<FixOutcome> batch = client.fix_batch(pings);
  client.reset();
  const std::vector<FixOutcome> after_reset = client.fix_batch(pings);
  ASSERT_EQ(single.size(), expected.size());
  ASSERT_EQ(batch.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_TRUE(same_outcome(expected[i], single[i])) << client.describe() << " ping " << i;
    EXPECT_TRUE(same_outcome(expected[i], batch[i])) << client.describe() << " batch ping " << i;
    EXPECT_TRUE(same_outcome(expected[i], after_reset[i])) << "after reset, ping " << i;
  }
}

class TransportEquivalence : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = conformance::standard_config();
    pings_ = varied_pings(config_);
  }
  std::vector<FixOutcome> in_process(const std::string& spec) {
    EstimatorOptions options;
    options.in_process = true;
    auto client = open_estimator(spec, options);
    client->configure(config_);
    return run_one_by_one(*client, pings_);
  }
  LblConfig config_;
  std::vector<Ping> pings_;
};

TEST_F(TransportEquivalence, BuiltinReferenceIsBitIdenticalOverEveryTransport) {
  const std::vector<FixOutcome> expected = in_process("builtin:reference");
  int ok = 0;
  for (const FixOutcome& f : expected) {
    ok += f.kind == FixKind::kOk;
  }
  ASSERT_GE(ok, 10) << "the pings should mostly give fixes";
  ASSERT_TRUE(expected[0].covariance_m2.has_value()) << "covariances are compared too";

  const EstimatorOptions options = options_with_timeout(5.0);
  auto isolated = open_isolated_plugin("builtin:reference", options);
  expect_same_as(expected, *isolated, config_, pings_);
  auto exec = open_estimator("exec:" + kPluginHost + " builtin:reference", options);
  expect_same_as(expected, *exec, config_, pings_);
  ListeningHost host("builtin:reference");
  auto tcp = open_estimator(host.url(), options);
  expect_same_as(expected, *tcp, config_, pings_);
}

TEST_F(TransportEquivalence, PluginsAreBitIdenticalIsolatedAndInProcess) {
  for (const std::string& plugin : {std::string(test_plugins::kReferencePlugin), kExamplePlugin}) {
    SCOPED_TRACE(plugin);
    const std::vector<FixOutcome> expected = in_process(plugin);
    auto isolated = open_estimator(plugin, options_with_timeout(5.0));  // isolated by default
    EXPECT_NE(isolated->describe().find("lblcheck-plugin-host"), std::string::npos)
        << isolated->describe();
    expect_same_as(expected, *isolated, config_, pings_);
    ListeningHost host(plugin);
    auto tcp = open_estimator(host.url(), options_with_timeout(5.0));
    expect_same_as(expected, *tcp, config_, pings_);
  }
}

TEST_F(TransportEquivalence, OptionsAndSeedReachTheIsolatedEstimator) {
  EstimatorOptions options = options_with_timeout(5.0);
  options.options["mode"] = "ok";
  options.options["trigger_t_s"] = "1";
  auto client = open_estimator(kMisbehavingPlugin, options);
  client->configure(config_);
  const FixOutcome fix = client->fix(pings_[0]);
  EXPECT_EQ(fix.kind, FixKind::kOk);
  EXPECT_EQ(fix.reason, "misbehaving plugin, mode ok");
  EstimatorOptions unknown = options_with_timeout(5.0);
  unknown.options["no_such_option"] = "1";
  auto example = open_estimator(kExamplePlugin, unknown);
  try {
    example->configure(config_);
    FAIL() << "an unknown option must be refused at configure";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown option 'no_such_option'"), std::string::npos)
        << e.what();
  }
}

// The whole conformance battery over each out-of-process transport.
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(IsolatedReferencePlugin,
                                        std::string(test_plugins::kReferencePlugin),
                                        options_with_timeout(5.0));
LBLCHECK_CONFORMANCE_SUITE_WITH_OPTIONS(ExecReference, "exec:" + kPluginHost + " builtin:reference",
                                        options_with_timeout(5.0));

}  // namespace
}  // namespace lblcheck::transport_test
