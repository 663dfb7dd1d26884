#include "reports/junit.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include <libxml/parser.h>
#include <libxml/xpath.h>
#include "figure_fixtures.h"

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

// The document parsed by libxml2, a conforming XML 1.0 parser: a malformed
// document, an undefined entity, an unescaped '&' or a repeated attribute is
// an error, so that a writer that forgets to escape cannot pass.
struct XmlDoc {
  xmlDocPtr doc = nullptr;
  XmlDoc() = default;
  XmlDoc(const XmlDoc&) = delete;
  XmlDoc& operator=(const XmlDoc&) = delete;
  ~XmlDoc() {
    if (doc != nullptr) xmlFreeDoc(doc);
  }
  xmlNodePtr root() const { return xmlDocGetRootElement(doc); }
};

::testing::AssertionResult parses(const std::string& xml, XmlDoc* out) {
  out->doc = xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "junit.xml", "UTF-8",
                           XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (out->doc != nullptr) return ::testing::AssertionSuccess();
  const xmlError* e = xmlGetLastError();
  return ::testing::AssertionFailure() << (e != nullptr ? e->message : "not XML") << "\n" << xml;
}

// Every element named `name` below `node`, in document order.
std::vector<xmlNodePtr> all(const XmlDoc& d, xmlNodePtr node, const char* name) {
  std::vector<xmlNodePtr> out;
  xmlXPathContextPtr ctx = xmlXPathNewContext(d.doc);
  ctx->node = node;
  const std::string path = std::string(".//") + name;
  xmlXPathObjectPtr found = xmlXPathEvalExpression(BAD_CAST path.c_str(), ctx);
  if (found != nullptr && found->nodesetval != nullptr)
    for (int i = 0; i < found->nodesetval->nodeNr; ++i)
      out.push_back(found->nodesetval->nodeTab[i]);
  xmlXPathFreeObject(found);
  xmlXPathFreeContext(ctx);
  return out;
}

std::string owned(xmlChar* text) {
  std::string out = text != nullptr ? reinterpret_cast<const char*>(text) : "";
  xmlFree(text);
  return out;
}
std::string attr(xmlNodePtr node, const char* key) {
  return owned(xmlGetProp(node, BAD_CAST key));
}
std::string text(xmlNodePtr node) {
  return owned(xmlNodeGetContent(node));
}
std::string name(xmlNodePtr node) {
  return reinterpret_cast<const char*>(node->name);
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
  XmlDoc parsed;
  ASSERT_TRUE(parses(xml, &parsed));
  const xmlNodePtr doc = parsed.root();
  EXPECT_EQ(name(doc), "testsuites");
  EXPECT_EQ(attr(doc, "tests"), "5");
  EXPECT_EQ(attr(doc, "failures"), "1");
  EXPECT_EQ(attr(doc, "errors"), "1");
  EXPECT_EQ(attr(doc, "skipped"), "1");

  const auto suites = all(parsed, doc, "testsuite");
  ASSERT_EQ(suites.size(), 2u);
  EXPECT_EQ(attr(suites[0], "name"), "sweep.regions");
  EXPECT_EQ(attr(suites[0], "tests"), "3");
  EXPECT_EQ(attr(suites[0], "timestamp"), "2024-05-01T12:00:00");
  EXPECT_EQ(attr(suites[1], "tests"), "2");
  EXPECT_EQ(attr(suites[1], "failures"), "0");

  const auto props = all(parsed, suites[0], "property");
  ASSERT_EQ(props.size(), 2u);
  EXPECT_EQ(attr(props[1], "value"), "builtin:paper-like");

  const auto cases = all(parsed, doc, "testcase");
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(attr(cases[0], "name"), "region 1 <ESTIMATOR_DEFECT> at (50, 50)");
  const auto failures = all(parsed, doc, "failure");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(attr(failures[0], "message"), "error 12.5 m > tolerance & \"bound\"");
  EXPECT_EQ(attr(failures[0], "type"), "ESTIMATOR_DEFECT");
  EXPECT_EQ(text(failures[0]), "lblcheck replay region-1.yaml --estimator builtin:paper-like");
  EXPECT_EQ(all(parsed, doc, "error").size(), 1u);
  EXPECT_EQ(all(parsed, doc, "skipped").size(), 1u);
  EXPECT_EQ(attr(cases[3], "time"), "0.000000");
  ASSERT_EQ(all(parsed, doc, "system-out").size(), 1u);
  EXPECT_EQ(text(all(parsed, doc, "system-out")[0]), "1000000 cells, 0 disagreements");
}

TEST(Junit, ControlCharactersAndBadUtf8NeverBreakTheDocument) {
  const std::string xml = junit_xml(sample_suites());
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
  EXPECT_EQ(xml.find('\xff'), std::string::npos);
  XmlDoc parsed;
  ASSERT_TRUE(parses(xml, &parsed));
  const auto errors = all(parsed, parsed.root(), "error");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(attr(errors[0], "message").find("\xEF\xBF\xBD"), std::string::npos);
}

TEST(Junit, EmptyReportIsValid) {
  XmlDoc parsed;
  ASSERT_TRUE(parses(junit_xml({}), &parsed));
  EXPECT_EQ(attr(parsed.root(), "tests"), "0");
}

TEST(Junit, TheParserRefusesWhatIsNotXml) {
  // The checks above mean something only if the parser is strict enough.
  XmlDoc parsed;
  EXPECT_FALSE(parses("<a><b></a>", &parsed));
  EXPECT_FALSE(parses("<a x=\"1\" x=\"2\"/>", &parsed));
  EXPECT_FALSE(parses("<a>&bogus;</a>", &parsed));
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
