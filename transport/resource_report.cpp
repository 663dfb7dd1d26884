#include "transport/resource_report.h"

#include <cmath>
#include <cstdio>

namespace lblcheck {
namespace {

std::string figure_text(const ResourceFigure& f) {
  if (!std::isfinite(f.value)) return "-";
  char text[48];
  std::snprintf(text, sizeof text, f.integer ? "%.0f" : "%.4g", f.value);
  return text;
}

}  // namespace

nlohmann::json resources_json(const ResourceSummary& summary, const ResourceLimits& limits) {
  nlohmann::json j = nlohmann::json::object();
  for (const ResourceFigure& f : resource_figures(summary)) {
    if (!std::isfinite(f.value))
      j[f.name] = nullptr;
    else if (f.integer)
      j[f.name] = static_cast<int64_t>(f.value);
    else
      j[f.name] = f.value;
  }
  j["rss_measured"] = summary.rss_measured;
  j["leak_judged"] = summary.leak_judged;
  if (!summary.leak_judged) j["leak_not_judged_why"] = summary.leak_not_judged_why;
  j["leak_threshold_bytes_per_fix"] = limits.leak_threshold_bytes_per_fix;
  j["leak_min_fixes"] = limits.leak_min_fixes;
  j["leak_min_growth_bytes"] = limits.leak_min_growth_bytes;
  return j;
}

nlohmann::json resource_failures_json(const std::vector<ResourceFailure>& failures) {
  nlohmann::json out = nlohmann::json::array();
  for (const ResourceFailure& f : failures)
    out.push_back({{"signature", f.signature}, {"verdict", f.verdict}, {"detail", f.detail}});
  return out;
}

reports::JunitSuite resources_junit_suite(const ResourceSummary& summary,
                                          const std::vector<ResourceFailure>& failures) {
  reports::JunitSuite suite;
  suite.name = "fuzz.resources";
  const auto add = [&](const std::string& name, const char* verdict) {
    reports::JunitCase c;
    c.name = name;
    c.classname = suite.name;
    c.system_out = describe_resources(summary);
    for (const ResourceFailure& f : failures) {
      if (f.verdict != verdict) continue;
      c.outcome = reports::JunitOutcome::kFailure;
      c.type = f.verdict;
      c.message = f.detail;
      c.details = f.signature;
    }
    suite.cases.push_back(std::move(c));
  };
  add("no fix over the deadline", "DEADLINE_MISS");
  add("no resident-memory leak", "LEAK");
  return suite;
}

void add_resources_section(reports::HtmlPage& page, const ResourceSummary& summary,
                           const ResourceLimits& limits,
                           const std::vector<ResourceFailure>& failures, const std::string& scope,
                           const std::string& failure_scope) {
  page.heading("Resources");
  std::vector<std::vector<std::string>> rows;
  for (const ResourceFigure& f : resource_figures(summary))
    rows.push_back({f.name, figure_text(f)});
  page.table({"figure", "value"}, rows,
             "Measured over " + scope +
                 " (timing: not reproducible, never compared). "
                 "Latency from the request to the answer, transport included; crashes and timeouts "
                 "are not timed. Resident memory of the estimator's process, sampled every " +
                 std::to_string(ResourceMeter::kSampleEveryFixes) + " fixes after the first " +
                 std::to_string(ResourceMeter::kWarmupFixes) + ".");
  std::string leak = summary.leak_judged
                         ? "Leak judged: LEAK above " +
                               figure_text({"", limits.leak_threshold_bytes_per_fix, false}) +
                               " bytes per fix with more than " +
                               std::to_string(limits.leak_min_growth_bytes) + " bytes of growth."
                         : "Leak not judged: " + summary.leak_not_judged_why + ".";
  page.paragraph(leak);
  if (failures.empty()) {
    page.paragraph("No resource failure.");
    return;
  }
  std::vector<std::vector<std::string>> fail_rows;
  for (const ResourceFailure& f : failures) fail_rows.push_back({f.signature, f.detail});
  page.table({"signature", "what"}, fail_rows, failure_scope);
}

}  // namespace lblcheck
