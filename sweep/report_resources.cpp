// What the estimator cost during the sweep: latency and resident memory over
// the cells this run computed, every worker's estimator together, and the
// resource verdicts. Timing is not reproducible: it is in summary.json and
// index.html, documented as timing, and never in cells.csv or regions.json.
#include <cmath>
#include <cstdio>

#include "sweep/report.h"

namespace lblcheck::sweep {

std::vector<ResourceFailure> resource_failures(const SweepReportInputs& in) {
  return judge_resources(in.result.resources, in.options.resources);
}

bool sweep_failed(const SweepReportInputs& in) {
  return has_estimator_defect(in.regions) || !resource_failures(in).empty();
}

nlohmann::json resources_json(const SweepReportInputs& in) {
  const ResourceSummary& s = in.result.resources;
  const ResourceLimits& limits = in.options.resources;
  nlohmann::json j = nlohmann::json::object();
  for (const ResourceFigure& f : resource_figures(s)) {
    if (!std::isfinite(f.value))
      j[f.name] = nullptr;
    else if (f.integer)
      j[f.name] = static_cast<int64_t>(f.value);
    else
      j[f.name] = f.value;
  }
  j["rss_measured"] = s.rss_measured;
  j["leak_judged"] = s.leak_judged;
  if (!s.leak_judged) j["leak_not_judged_why"] = s.leak_not_judged_why;
  j["leak_threshold_bytes_per_fix"] = limits.leak_threshold_bytes_per_fix;
  j["leak_min_fixes"] = limits.leak_min_fixes;
  j["leak_min_growth_bytes"] = limits.leak_min_growth_bytes;
  nlohmann::json failures = nlohmann::json::array();
  for (const ResourceFailure& f : resource_failures(in))
    failures.push_back({{"signature", f.signature}, {"verdict", f.verdict}, {"detail", f.detail}});
  j["failures"] = failures;
  return j;
}

void add_resources_section(reports::HtmlPage& page, const SweepReportInputs& in) {
  const ResourceSummary& s = in.result.resources;
  page.heading("Resources");
  std::vector<std::vector<std::string>> rows;
  for (const ResourceFigure& f : resource_figures(s)) {
    char text[48] = "-";
    if (std::isfinite(f.value))
      std::snprintf(text, sizeof text, f.integer ? "%.0f" : "%.4g", f.value);
    rows.push_back({f.name, text});
  }
  page.table({"figure", "value"}, rows,
             "Timing, not reproducible: over the cells this run computed, every worker's "
             "estimator together (latency from the request to the answer, transport included; "
             "crashes and timeouts are not timed; resident memory of the estimator processes, "
             "sampled every " +
                 std::to_string(ResourceMeter::kSampleEveryFixes) + " fixes after the first " +
                 std::to_string(ResourceMeter::kWarmupFixes) + ").");
  if (!s.leak_judged) page.paragraph("Leak not judged: " + s.leak_not_judged_why + ".");
  const std::vector<ResourceFailure> failures = resource_failures(in);
  if (failures.empty()) {
    page.paragraph("No resource failure.");
    return;
  }
  std::vector<std::vector<std::string>> fail_rows;
  for (const ResourceFailure& f : failures) fail_rows.push_back({f.signature, f.detail});
  page.table({"signature", "what"}, fail_rows, "Failures of the sweep as a whole (no cell).");
}

}  // namespace lblcheck::sweep
