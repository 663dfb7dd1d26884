// The provenance record: the same six keys in JSON, in JUnit properties
// (first in every suite) and in CSV sidecars; the version from the build,
// the command line quoted so it pastes back, the date in ISO 8601 UTC.
#include "reports/provenance.h"

#include <gtest/gtest.h>

#include "core/build_version.h"
#include "core/invocation.h"
#include "reports/json_io.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck::reports {
namespace {

const std::vector<std::string> kKeys = {"lblcheck_version", "command_line",
                                        "date_utc",         "scenario_fingerprint",
                                        "estimator_name",   "estimator_version"};

TEST(Provenance, VersionComesFromTheBuild) {
  const std::string v = build_version();
  EXPECT_FALSE(v.empty());
  EXPECT_NE(v, "unknown");
  // The project version leads: "0.1.0", "0.1.0+g<describe>" or a tag.
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(v[0])) || v[0] == 'v') << v;
  EXPECT_EQ(this_run_provenance("").lblcheck_version, v);
}

TEST(Provenance, JsonAndJunitCarryTheSameKeys) {
  const Provenance p{"1.2.3",
                     "lblcheck sweep -o 'a b'",
                     "2026-01-02T03:04:05Z",
                     "fnv1a64:0123456789abcdef",
                     "reference",
                     "1.0"};
  const nlohmann::json j = provenance_json(p);
  ASSERT_EQ(j.size(), kKeys.size());
  for (const std::string& k : kKeys) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["command_line"], "lblcheck sweep -o 'a b'");
  EXPECT_EQ(j["estimator_version"], "1.0");

  std::vector<JunitSuite> suites(2);
  suites[1].properties = {{"seed", "7"}};
  add_provenance_properties(suites, p);
  for (const JunitSuite& s : suites) {
    ASSERT_GE(s.properties.size(), kKeys.size());
    for (std::size_t i = 0; i < kKeys.size(); ++i) {
      EXPECT_EQ(s.properties[i].first, kKeys[i]);
      EXPECT_EQ(s.properties[i].second, j[kKeys[i]].get<std::string>());
    }
  }
  EXPECT_EQ(suites[1].properties.back(), (std::pair<std::string, std::string>{"seed", "7"}));
  const std::string xml = junit_xml(suites);
  EXPECT_NE(xml.find("<property name=\"date_utc\" value=\"2026-01-02T03:04:05Z\"/>"),
            std::string::npos)
      << xml;
}

TEST(Provenance, SidecarSitsBesideTheCsv) {
  const auto dir = lblcheck::test_support::fresh_scratch_dir("provenance_sidecar");
  std::filesystem::create_directories(dir);
  const std::filesystem::path csv = dir / "signal.csv";
  EXPECT_EQ(csv_sidecar_path(csv), dir / "signal.csv.json");
  write_csv_sidecar(csv, this_run_provenance("fnv1a64:0000000000000001"),
                    {{"scenario", "paper"}, {"note", "n"}});
  const nlohmann::json j = read_json(dir / "signal.csv.json");
  EXPECT_EQ(j["file"], "signal.csv");
  EXPECT_EQ(j["scenario"], "paper");
  EXPECT_EQ(j["provenance"]["scenario_fingerprint"], "fnv1a64:0000000000000001");
  EXPECT_EQ(j["provenance"]["lblcheck_version"], build_version());
}

TEST(Invocation, CommandLineIsQuotedToPasteBack) {
  EXPECT_EQ(shell_quote("plain-word_1.csv"), "plain-word_1.csv");
  EXPECT_EQ(shell_quote("--area-m=0,0,100,100"), "--area-m=0,0,100,100");
  EXPECT_EQ(shell_quote("two words"), "'two words'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
  const char* argv[] = {"lblcheck", "sweep", "-o", "out dir"};
  record_invocation(4, argv);
  EXPECT_EQ(invocation().command_line, "lblcheck sweep -o 'out dir'");
  EXPECT_EQ(this_run_provenance("").command_line, "lblcheck sweep -o 'out dir'");
}

TEST(Invocation, DatesAreIso8601Utc) {
  EXPECT_EQ(iso8601_utc(0), "1970-01-01T00:00:00Z");
  EXPECT_EQ(iso8601_utc(1797000000), "2026-12-11T14:40:00Z");
  const std::string now = invocation().started_utc;
  ASSERT_EQ(now.size(), 20u) << now;
  EXPECT_EQ(now[10], 'T');
  EXPECT_EQ(now.back(), 'Z');
}

}  // namespace
}  // namespace lblcheck::reports
