// The report folder: the same three files as a sweep's report (index.html,
// summary.json, junit.xml), failures marked new or known, and what the
// estimator cost (latency, resident memory) with the resource verdicts.
#include <nlohmann/json.hpp>

#include "transport/resource_report.h"

#include "core/atomic_file.h"
#include "fuzz/fuzz_figures.h"
#include "fuzz/fuzz_runner.h"
#include "reports/html_page.h"
#include "reports/json_io.h"
#include "reports/junit.h"
#include "reports/plot.h"
#include "reports/provenance.h"

namespace lblcheck::fuzz {

void write_fuzz_report(const FuzzOptions& o, const FuzzReport& report,
                       const std::filesystem::path& dir) {
  ensure_directory(dir);
  // The cases are generated from the seed, not read from a scenario: no
  // scenario fingerprint.
  const reports::Provenance provenance = reports::this_run_provenance(
      "", report.estimator_identity.name, report.estimator_identity.version);
  nlohmann::json summary;
  summary[reports::kProvenanceKey] = reports::provenance_json(provenance);
  summary["estimator"] = o.estimator_spec;
  summary["seed"] = o.seed;
  summary["time_budget_s"] = o.time_budget_s;
  summary["elapsed_s"] = report.elapsed_s;
  summary["cases"] = report.cases;
  summary["interrupted"] = report.interrupted;
  summary["corpus_replayed"] = report.corpus_replayed;
  summary["corpus_still_failing"] = report.corpus_still_failing;
  summary["passed"] = !report.failed();
  summary["capabilities"] = report.capabilities;
  summary["capability_limits"] = report.capability_limits;
  nlohmann::json props = nlohmann::json::array();
  std::vector<reports::JunitSuite> suites;
  std::vector<std::vector<std::string>> prop_rows, fail_rows;
  for (Property p : o.properties) {
    const auto it = report.stats.find(p);
    const PropertyStats st = it == report.stats.end() ? PropertyStats{} : it->second;
    props.push_back({{"property", to_string(p)},
                     {"number", static_cast<int>(p)},
                     {"cases", st.cases},
                     {"passed", st.passed},
                     {"discarded", st.discarded},
                     {"failed", st.failed}});
    prop_rows.push_back({std::to_string(static_cast<int>(p)) + " " + to_string(p),
                         std::to_string(st.cases), std::to_string(st.passed),
                         std::to_string(st.discarded), std::to_string(st.failed)});
    reports::JunitSuite suite;
    suite.name = std::string("fuzz.") + to_string(p);
    reports::JunitCase holds;
    holds.name = std::string(to_string(p)) + " holds on " + std::to_string(st.cases) + " cases";
    holds.classname = suite.name;
    for (const FailureRecord& f : report.failures) {
      if (f.property != p) continue;
      reports::JunitCase c;
      c.name = f.signature;
      c.classname = suite.name;
      const bool error = f.result.outcome == FixKind::kCrash ||
                         f.result.outcome == FixKind::kTimeout ||
                         f.result.outcome == FixKind::kSandboxViolation;
      c.outcome = error ? reports::JunitOutcome::kError : reports::JunitOutcome::kFailure;
      c.type = f.known ? "KNOWN" : "NEW";
      c.message = f.result.detail;
      c.details = f.command;
      suite.cases.push_back(c);
      holds.outcome = reports::JunitOutcome::kFailure;
      holds.message = "see the failures of this suite";
    }
    suite.cases.insert(suite.cases.begin(), holds);
    suites.push_back(std::move(suite));
  }
  summary["properties"] = props;
  nlohmann::json fails = nlohmann::json::array();
  for (const FailureRecord& f : report.failures) {
    fails.push_back(
        {{"signature", f.signature},
         {"property", to_string(f.property)},
         {"outcome", to_string(f.result.outcome)},
         {"finding", f.result.finding},
         {"flags", flags_to_string(f.result.flags)},
         {"reason", f.result.reason},
         {"where", coarse_location(f.genome)},
         {"status", f.known ? "known" : "new"},
         {"detail", f.result.detail},
         {"truth_m",
          {f.result.truth_end_m.x(), f.result.truth_end_m.y(), f.result.truth_end_m.z()}},
         {"reproducer", f.reproducer.string()},
         {"command", f.command},
         {"case", f.case_index},
         {"shrink_steps", f.shrink_steps},
         {"found_after_s", f.found_after_s}});
    fail_rows.push_back({f.known ? "known" : "NEW", f.signature, f.result.detail,
                         f.reproducer.string(), f.command});
  }
  summary["failures"] = fails;
  summary["resources"] = resources_json(report.resources, o.resources);
  summary["resource_failures"] = resource_failures_json(report.resource_failures);
  suites.push_back(resources_junit_suite(report.resources, report.resource_failures));
  reports::write_json(dir / "summary.json", summary);
  reports::add_provenance_properties(suites, provenance);
  reports::write_junit(dir / "junit.xml", suites);

  reports::HtmlPage page("lblcheck fuzz: " + o.estimator_spec);
  page.paragraph("Estimator " + o.estimator_spec + ", seed " + std::to_string(o.seed) + ", " +
                 std::to_string(report.cases) + " new cases in " +
                 std::to_string(report.elapsed_s) +
                 " s; corpus: " + std::to_string(report.corpus_replayed) + " replayed, " +
                 std::to_string(report.corpus_still_failing) + " still failing.");
  page.paragraph("Declared capabilities: " + report.capabilities + ".");
  if (!report.capability_limits.empty()) {
    std::vector<std::vector<std::string>> limit_rows;
    for (const auto& [limit, cases] : report.capability_limits)
      limit_rows.push_back({limit, std::to_string(cases)});
    page.heading("Capability limits (create() refused layouts the harness holds valid)");
    page.table({"the estimator", "cases"}, limit_rows);
  }
  page.heading("Properties");
  ensure_directory(dir / "figures");
  reports::render_line_plot(failures_per_property_plot(o, report),
                            dir / "figures" / "properties.png");
  page.figure(dir / "figures" / "properties.png",
              "Failing cases (red stems) and distinct failure signatures (circles) per property.");
  reports::render_line_plot(signatures_over_cases_plot(report),
                            dir / "figures" / "signatures_over_cases.png");
  page.figure(dir / "figures" / "signatures_over_cases.png",
              "Distinct failure signatures found against cases run (corpus replays left out): "
              "still climbing at the end, a longer run would likely find more.");
  page.table({"property", "cases", "passed", "discarded (precondition)", "failed"}, prop_rows);
  page.heading("Failures (one per signature)");
  if (fail_rows.empty())
    page.paragraph("No property failed.");
  else
    page.table({"status", "signature", "what", "reproducer", "reproduce with"}, fail_rows);
  add_resources_section(page, report.resources, o.resources, report.resource_failures,
                        "every fix of the run", "Failures of the run as a whole (no reproducer).");
  page.write(dir / "index.html");
}

}  // namespace lblcheck::fuzz
