// What the estimator cost during the sweep: latency and resident memory over
// the cells this run computed, every worker's estimator together, and the
// resource verdicts. Timing is not reproducible: it is in summary.json and
// index.html, documented as timing, and never in cells.csv or regions.json.
#include "sweep/report.h"
#include "transport/resource_report.h"

namespace lblcheck::sweep {

std::vector<ResourceFailure> resource_failures(const SweepReportInputs& in) {
  return judge_resources(in.result.resources, in.options.resources);
}

bool sweep_failed(const SweepReportInputs& in) {
  return has_estimator_defect(in.regions) || !resource_failures(in).empty();
}

nlohmann::json resources_json(const SweepReportInputs& in) {
  nlohmann::json j = lblcheck::resources_json(in.result.resources, in.options.resources);
  j["failures"] = resource_failures_json(resource_failures(in));
  return j;
}

void add_resources_section(reports::HtmlPage& page, const SweepReportInputs& in) {
  lblcheck::add_resources_section(page, in.result.resources, in.options.resources,
                                  resource_failures(in),
                                  "the cells this run computed, every worker's estimator together",
                                  "Failures of the sweep as a whole (no cell).");
}

}  // namespace lblcheck::sweep
