#include "reports/junit.h"

#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "reports/internal/markup_escape.h"

namespace lblcheck::reports {
namespace {

JunitCounts count_cases(const std::vector<JunitCase>& cases) {
  JunitCounts c;
  for (const auto& tc : cases) {
    ++c.tests;
    if (tc.outcome == JunitOutcome::kFailure) ++c.failures;
    if (tc.outcome == JunitOutcome::kError) ++c.errors;
    if (tc.outcome == JunitOutcome::kSkipped) ++c.skipped;
    if (std::isfinite(tc.time_s) && tc.time_s > 0) c.time_s += tc.time_s;
  }
  return c;
}

// Seconds with millisecond-or-better precision; non-finite or negative
// times (a clock glitch) are written as 0 so parsers never see "nan".
std::string seconds(double t) {
  if (!std::isfinite(t) || t < 0) t = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

std::string attr(std::string_view key, std::string_view value) {
  std::string out = " ";
  out += key;
  out += "=\"";
  out += escape_markup(value);
  out += '"';
  return out;
}

std::string counts_attrs(const JunitCounts& c) {
  return attr("tests", std::to_string(c.tests)) + attr("failures", std::to_string(c.failures)) +
         attr("errors", std::to_string(c.errors)) + attr("skipped", std::to_string(c.skipped)) +
         attr("time", seconds(c.time_s));
}

void append_case(std::string& out, const JunitCase& tc) {
  out += "    <testcase" + attr("name", tc.name) + attr("classname", tc.classname) +
         attr("time", seconds(tc.time_s));
  const bool has_body = tc.outcome != JunitOutcome::kPassed || !tc.system_out.empty();
  if (!has_body) {
    out += "/>\n";
    return;
  }
  out += ">\n";
  const char* element = tc.outcome == JunitOutcome::kFailure   ? "failure"
                        : tc.outcome == JunitOutcome::kError   ? "error"
                        : tc.outcome == JunitOutcome::kSkipped ? "skipped"
                                                               : nullptr;
  if (element) {
    out += std::string("      <") + element + attr("message", tc.message);
    if (tc.outcome != JunitOutcome::kSkipped) out += attr("type", tc.type);
    if (tc.details.empty()) {
      out += "/>\n";
    } else {
      out += ">";
      out += escape_markup(tc.details);
      out += std::string("</") + element + ">\n";
    }
  }
  if (!tc.system_out.empty())
    out += "      <system-out>" + escape_markup(tc.system_out) + "</system-out>\n";
  out += "    </testcase>\n";
}

}  // namespace

JunitCounts junit_counts(const std::vector<JunitSuite>& suites) {
  JunitCounts total;
  for (const auto& s : suites) {
    const JunitCounts c = count_cases(s.cases);
    total.tests += c.tests;
    total.failures += c.failures;
    total.errors += c.errors;
    total.skipped += c.skipped;
    total.time_s += c.time_s;
  }
  return total;
}

std::string junit_xml(const std::vector<JunitSuite>& suites, std::string_view name) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites" + attr("name", name) + counts_attrs(junit_counts(suites)) + ">\n";
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const JunitSuite& s = suites[i];
    out += "  <testsuite" + attr("name", s.name) + attr("id", std::to_string(i)) +
           counts_attrs(count_cases(s.cases));
    if (!s.timestamp.empty()) out += attr("timestamp", s.timestamp);
    out += ">\n";
    if (!s.properties.empty()) {
      out += "    <properties>\n";
      for (const auto& [key, value] : s.properties)
        out += "      <property" + attr("name", key) + attr("value", value) + "/>\n";
      out += "    </properties>\n";
    }
    for (const auto& tc : s.cases) append_case(out, tc);
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

void write_junit(const std::filesystem::path& path, const std::vector<JunitSuite>& suites,
                 std::string_view name) {
  write_file_atomic(path, junit_xml(suites, name));
}

}  // namespace lblcheck::reports
