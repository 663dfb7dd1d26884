// JUnit XML, the format CI dashboards (GitLab, Jenkins, GitHub actions
// reporters) read: one <testsuite> per check family, one <testcase> per
// region or check. Written atomically, all text XML-escaped.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lblcheck::reports {

enum class JunitOutcome {
  kPassed,
  kFailure,  // an assertion did not hold (a failure region, a wrong fix)
  kError,    // the thing under test could not run (crash, timeout)
  kSkipped,
};

struct JunitCase {
  std::string name;
  std::string classname;  // dashboards group by this; e.g. "sweep.regions"
  double time_s = 0.0;
  JunitOutcome outcome = JunitOutcome::kPassed;
  std::string message;  // failure/error/skipped message attribute
  std::string type;     // failure/error type attribute, e.g. "ESTIMATOR_DEFECT"
  std::string details;  // element text: reproducer command, worst cell...
  std::string system_out;
};

struct JunitSuite {
  std::string name;
  std::string timestamp;  // ISO 8601; empty = omitted
  std::vector<std::pair<std::string, std::string>> properties;
  std::vector<JunitCase> cases;
};

// Totals as written in the <testsuites> attributes.
struct JunitCounts {
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double time_s = 0.0;
};
JunitCounts junit_counts(const std::vector<JunitSuite>& suites);

// The XML document; `name` labels the <testsuites> element.
std::string junit_xml(const std::vector<JunitSuite>& suites, std::string_view name = "lblcheck");

// Writes junit_xml() to `path` atomically.
void write_junit(const std::filesystem::path& path, const std::vector<JunitSuite>& suites,
                 std::string_view name = "lblcheck");

}  // namespace lblcheck::reports
