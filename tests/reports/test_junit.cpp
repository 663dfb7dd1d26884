#include "reports/junit.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "figure_fixtures.h"
#include "mini_xml.h"

namespace lblcheck::reports {
namespace {

std::vector<JunitSuite> sample_suites() {
  JunitSuite regions;
  regions.name = "sweep.regions";
  regions.timestamp = "2024-05-01T12:00:00";
  regions.properties = {{"scenario", "paper"}, {"estimator", "builtin:paper-like"}};
  JunitCase defect;
  defect.name = "region 1 <ESTIMATOR_DEFECT> at (50, 50)";
  defect.classname = "sweep.regions";
  defect.outcome = JunitOutcome::kFailure;
  defect.type = "ESTIMATOR_DEFECT";
  defect.message = "error 12.5 m > tolerance & \"bound\"";
  defect.details = "lblcheck replay region-1.yaml --estimator builtin:paper-like";
  defect.time_s = 0.25;
  JunitCase crash;
  crash.name = "region 2";
  crash.outcome = JunitOutcome::kError;
  crash.type = "CRASH";
  crash.message = std::string("signal 11 \x01 bad byte \xff");
  JunitCase geometry;
  geometry.name = "region 3";
  geometry.outcome = JunitOutcome::kSkipped;
  geometry.message = "GEOMETRY_LIMIT: not the estimator's fault";
  regions.cases = {defect, crash, geometry};

  JunitSuite checks;
  checks.name = "sweep.checks";
  JunitCase ok;
  ok.name = "no crash cells";
  ok.time_s = std::numeric_limits<double>::quiet_NaN();  // written as 0
  JunitCase with_out;
  with_out.name = "oracle consistent";
  with_out.system_out = "1000000 cells, 0 disagreements";
  checks.cases = {ok, with_out};
  return {regions, checks};
}

TEST(Junit, CountsPerOutcome) {
  const JunitCounts c = junit_counts(sample_suites());
  EXPECT_EQ(c.tests, 5u);
  EXPECT_EQ(c.failures, 1u);
  EXPECT_EQ(c.errors, 1u);
  EXPECT_EQ(c.skipped, 1u);
  EXPECT_DOUBLE_EQ(c.time_s, 0.25);
}

TEST(Junit, WellFormedAndReadsBack) {
  const std::string xml = junit_xml(sample_suites());
  std::string error;
  const auto doc = test::parse_xml(xml, &error);
  ASSERT_TRUE(doc.has_value()) << error << "\n" << xml;
  EXPECT_EQ(doc->name, "testsuites");
  EXPECT_EQ(doc->attr("tests"), "5");
  EXPECT_EQ(doc->attr("failures"), "1");
  EXPECT_EQ(doc->attr("errors"), "1");
  EXPECT_EQ(doc->attr("skipped"), "1");

  const auto suites = doc->all("testsuite");
  ASSERT_EQ(suites.size(), 2u);
  EXPECT_EQ(suites[0]->attr("name"), "sweep.regions");
  EXPECT_EQ(suites[0]->attr("tests"), "3");
  EXPECT_EQ(suites[0]->attr("timestamp"), "2024-05-01T12:00:00");
  EXPECT_EQ(suites[1]->attr("tests"), "2");
  EXPECT_EQ(suites[1]->attr("failures"), "0");

  const auto props = suites[0]->all("property");
  ASSERT_EQ(props.size(), 2u);
  EXPECT_EQ(props[1]->attr("value"), "builtin:paper-like");

  const auto cases = doc->all("testcase");
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(cases[0]->attr("name"), "region 1 <ESTIMATOR_DEFECT> at (50, 50)");
  const auto failures = doc->all("failure");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0]->attr("message"), "error 12.5 m > tolerance & \"bound\"");
  EXPECT_EQ(failures[0]->attr("type"), "ESTIMATOR_DEFECT");
  EXPECT_EQ(failures[0]->text, "lblcheck replay region-1.yaml --estimator builtin:paper-like");
  EXPECT_EQ(doc->all("error").size(), 1u);
  EXPECT_EQ(doc->all("skipped").size(), 1u);
  EXPECT_EQ(cases[3]->attr("time"), "0.000000");
  ASSERT_EQ(doc->all("system-out").size(), 1u);
  EXPECT_EQ(doc->all("system-out")[0]->text, "1000000 cells, 0 disagreements");
}

TEST(Junit, ControlCharactersAndBadUtf8NeverBreakTheDocument) {
  const std::string xml = junit_xml(sample_suites());
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
  EXPECT_EQ(xml.find('\xff'), std::string::npos);
  const auto doc = test::parse_xml(xml);
  ASSERT_TRUE(doc.has_value());
  const auto errors = doc->all("error");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0]->attr("message").find("\xEF\xBF\xBD"), std::string::npos);
}

TEST(Junit, EmptyReportIsValid) {
  const auto doc = test::parse_xml(junit_xml({}));
  ASSERT_TRUE(doc.has_value());
  EXPECT_EQ(doc->attr("tests"), "0");
}

TEST(Junit, WrittenAtomically) {
  const auto dir = test::fresh_dir("junit");
  write_junit(dir / "junit.xml", sample_suites());
  std::ifstream in(dir / "junit.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), junit_xml(sample_suites()));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
}

}  // namespace
}  // namespace lblcheck::reports
