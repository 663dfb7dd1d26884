// The resources part of a fuzz run's report: the `resources` and
// `resource_failures` of summary.json, a "Resources" section of index.html
// and a `fuzz.resources` JUnit suite. Resource failures are failures of the
// run as a whole: they have a signature, a verdict and figures, no genome.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "reports/html_page.h"
#include "reports/junit.h"
#include "transport/resource_meter.h"

namespace lblcheck::fuzz {

nlohmann::json resources_json(const ResourceSummary& summary, const ResourceLimits& limits);
nlohmann::json resource_failures_json(const std::vector<ResourceFailure>& failures);
reports::JunitSuite resources_junit_suite(const ResourceSummary& summary,
                                          const std::vector<ResourceFailure>& failures);
void add_resources_section(reports::HtmlPage& page, const ResourceSummary& summary,
                           const ResourceLimits& limits,
                           const std::vector<ResourceFailure>& failures);

}  // namespace lblcheck::fuzz
