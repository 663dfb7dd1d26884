// The certificate of a conformance run (conform.h): the HTML page and the
// JUnit XML, both rendered by reports/.
#include <filesystem>

#include "lblcheck/conformance/conform.h"
#include "reports/html_page.h"
#include "reports/json_io.h"
#include "reports/junit.h"
#include "reports/provenance.h"

namespace lblcheck::conformance {
namespace {

reports::JunitSuite suite_of(const ConformReport& report, CheckFamily family) {
  reports::JunitSuite suite;
  suite.name = std::string("conformance.") + to_string(family);
  // lblcheck_version with the rest of the provenance (add_provenance_properties).
  suite.properties = {{"estimator", report.estimator_spec},
                      {"estimator_describe", report.estimator},
                      {"seed", std::to_string(report.seed)},
                      {"property_cases", std::to_string(report.property_cases)}};
  for (const CheckVerdict& v : report.checks) {
    if (v.family != family) {
      continue;
    }
    reports::JunitCase c;
    c.name = v.name;
    c.classname = suite.name;
    c.time_s = v.time_s;
    if (v.passed) {
      c.system_out = v.detail;
    } else {
      c.outcome = reports::JunitOutcome::kFailure;
      c.type = "CONFORMANCE";
      c.message = v.detail;
      if (!v.genome.empty()) {
        c.details = "genome " + v.genome;
      }
    }
    suite.cases.push_back(std::move(c));
  }
  return suite;
}

std::vector<std::vector<std::string>> rows_of(const ConformReport& report, CheckFamily family) {
  std::vector<std::vector<std::string>> rows;
  for (const CheckVerdict& v : report.checks) {
    if (v.family != family) {
      continue;
    }
    rows.push_back({v.passed ? "PASS" : "FAIL", v.name, v.detail});
  }
  return rows;
}

nlohmann::json summary_of(const ConformReport& report, const reports::Provenance& provenance) {
  nlohmann::json checks = nlohmann::json::array();
  for (const CheckVerdict& v : report.checks) {
    nlohmann::json c = {{"family", to_string(v.family)},
                        {"name", v.name},
                        {"passed", v.passed},
                        {"detail", v.detail}};
    if (v.family == CheckFamily::kProperty)
      c.update({{"cases", v.cases},
                {"case_passes", v.case_passes},
                {"discards", v.discards},
                {"failures", v.failures},
                {"genome", v.genome}});
    checks.push_back(std::move(c));
  }
  return {{reports::kProvenanceKey, reports::provenance_json(provenance)},
          {"estimator", report.estimator_spec},
          {"estimator_describe", report.estimator},
          {"seed", report.seed},
          {"property_cases", report.property_cases},
          {"passed", report.passed()},
          {"failed_checks", report.failed_count()},
          {"checks", checks}};
}
}  // namespace

void write_certificate(const ConformReport& report, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  // The battery's cases are fixed in the library and the properties'
  // generated from the seed: no scenario file, no scenario fingerprint.
  const reports::Provenance provenance = reports::this_run_provenance(
      "", report.estimator_identity.name, report.estimator_identity.version);
  std::vector<reports::JunitSuite> suites{suite_of(report, CheckFamily::kBattery),
                                          suite_of(report, CheckFamily::kProperty)};
  reports::add_provenance_properties(suites, provenance);
  reports::write_junit(dir / "junit.xml", suites, "lblcheck conform");
  reports::write_json(dir / "summary.json", summary_of(report, provenance));

  const int total = static_cast<int>(report.checks.size());
  const int failed = report.failed_count();
  reports::HtmlPage page("lblcheck conformance certificate: " + report.estimator_spec);
  page.paragraph(report.passed()
                     ? "CONFORMS: the estimator passed all " + std::to_string(total) + " checks."
                     : "DOES NOT CONFORM: " + std::to_string(failed) + " of " +
                           std::to_string(total) + " checks failed.");
  page.paragraph("Estimator " + report.estimator_spec + " (" + report.estimator + "), judged by " +
                 "lblcheck " + report.lblcheck_version + "; property run seed " +
                 std::to_string(report.seed) + ", " + std::to_string(report.property_cases) +
                 " generated cases per property.");
  page.heading("Fixed battery (hand-picked cases on the paper's square)");
  page.table({"verdict", "check", "detail"}, rows_of(report, CheckFamily::kBattery));
  page.heading("Properties (generated cases, the genomes lblcheck fuzz draws for this seed)");
  page.table({"verdict", "property", "detail"}, rows_of(report, CheckFamily::kProperty));
  page.paragraph(
      "A failing property names the fuzz case index where it failed: lblcheck fuzz with the "
      "same seed and --max-cases beyond that index finds it again, shrinks it and writes a "
      "replayable reproducer.");
  page.write(dir / "index.html");
}

}  // namespace lblcheck::conformance
