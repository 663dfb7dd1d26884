// The resources part of a fuzz run's or a sweep's report, written once for
// both: the `resources` and `resource_failures` of summary.json, a
// "Resources" section of index.html and a `<suite>.resources` JUnit suite.
// Resource failures are failures of the run as a whole: they have a
// signature, a verdict and figures, no genome and no cell.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "reports/html_page.h"
#include "reports/junit.h"
#include "transport/resource_meter.h"

namespace lblcheck {

nlohmann::json resources_json(const ResourceSummary& summary, const ResourceLimits& limits);
nlohmann::json resource_failures_json(const std::vector<ResourceFailure>& failures);
reports::JunitSuite resources_junit_suite(const ResourceSummary& summary,
                                          const std::vector<ResourceFailure>& failures);
// `scope` says over what the figures were measured and what a failure is a
// failure of, in the page's words.
void add_resources_section(reports::HtmlPage& page, const ResourceSummary& summary,
                           const ResourceLimits& limits,
                           const std::vector<ResourceFailure>& failures, const std::string& scope,
                           const std::string& failure_scope);

}  // namespace lblcheck
