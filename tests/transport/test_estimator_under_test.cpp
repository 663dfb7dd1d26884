// EstimatorUnderTest: the transport a spec picks, the settings it refuses
// (naming the field), KEY=VALUE parsing, and the client it opens.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/errors.h"
#include "transport/estimator_under_test.h"
#include "transport/metered_client.h"

namespace lblcheck {
namespace {

EstimatorUnderTest named(const std::string& spec, bool in_process = false) {
  EstimatorUnderTest e;
  e.spec = spec;
  e.options.in_process = in_process;
  return e;
}

TEST(EstimatorUnderTest, TheSpecsPrefixPicksTheTransport) {
  EXPECT_EQ(named("builtin:reference").transport(), TransportKind::kBuiltin);
  EXPECT_EQ(named("exec:./nav --stdio").transport(), TransportKind::kExec);
  EXPECT_EQ(named("tcp://127.0.0.1:5000").transport(), TransportKind::kTcp);
  EXPECT_EQ(named("lib/nav.so").transport(), TransportKind::kPluginIsolated);
  EXPECT_EQ(named("lib/nav.so", true).transport(), TransportKind::kPluginInProcess);
  // --in-process only matters for a shared library.
  EXPECT_EQ(named("exec:./nav", true).transport(), TransportKind::kExec);
  EXPECT_STREQ(to_string(TransportKind::kPluginIsolated), "plugin, isolated");
}

TEST(EstimatorUnderTest, AnUnusableDeadlineIsAProblemNamingTheField) {
  EstimatorUnderTest e = named("builtin:reference");
  EXPECT_FALSE(e.problem().has_value());
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    e.options.fix_timeout_s = bad;
    const std::optional<FieldProblem> p = e.problem();
    ASSERT_TRUE(p.has_value()) << bad;
    EXPECT_EQ(p->field, "fix_timeout_s");
    EXPECT_NE(p->message.find("> 0 s"), std::string::npos) << p->message;
  }
  e.options.fix_timeout_s = 1e-3;
  EXPECT_FALSE(e.problem().has_value());
}

TEST(EstimatorUnderTest, KeyValuesAreSplitAtTheFirstEqualsAndLaterOnesWin) {
  std::map<std::string, std::string> into{{"a", "0"}, {"keep", "1"}};
  add_key_values({"a=1", "b=x=y", "a=2", "empty="}, "--estimator-opt", into);
  const std::map<std::string, std::string> want{
      {"a", "2"}, {"b", "x=y"}, {"empty", ""}, {"keep", "1"}};
  EXPECT_EQ(into, want);
}

TEST(EstimatorUnderTest, AMalformedKeyValueNamesWhereItCameFromAndQuotesIt) {
  for (const std::string bad : {"novalue", "=5", ""}) {
    std::map<std::string, std::string> into;
    try {
      add_key_values({"ok=1", bad}, "estimator.options", into);
      FAIL() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "estimator.options");
      EXPECT_NE(std::string(e.what()).find("expected KEY=VALUE, got '" + bad + "'"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(EstimatorUnderTest, OpensTheNamedEstimatorWithItsOptions) {
  EstimatorUnderTest e = named("builtin:reference");
  e.options.options = {{"no_such_option", "1"}};
  e.options.seed = 42;
  const EstimatorUnderTest bare = e.without_options();
  EXPECT_TRUE(bare.options.options.empty());
  EXPECT_EQ(bare.options.seed, 42u);
  EXPECT_EQ(bare.spec, e.spec);
  auto client = bare.open();
  EXPECT_NE(client->describe().find("builtin:reference"), std::string::npos);
  EXPECT_THROW(named("builtin:no-such-estimator").open(), SetupError);
}

TEST(EstimatorUnderTest, AnInProcessEstimatorCannotSteerNorCanItsMeter) {
  auto client = named("builtin:reference").open();
  EXPECT_EQ(client->steering(), nullptr);
  MeteredClient metered(named("builtin:reference").open());
  EXPECT_EQ(metered.steering(), nullptr);
}

}  // namespace
}  // namespace lblcheck
