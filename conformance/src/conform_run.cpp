// The whole conformance run (conform.h): the battery, then a bounded run of
// every property on the genomes the fuzzer would draw.
#include <chrono>
#include <cmath>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "lblcheck/conformance/conform.h"
#include "lblcheck/conformance/option_check.h"

namespace lblcheck::conformance {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Fails with SetupError when the estimator cannot be reached or refuses the
// user's options; a crash or refusal of the paper's square without options
// is the estimator's defect, which the checks report one by one.
// Returns what the estimator says it is.
std::string check_opens(const std::string& spec, const EstimatorOptions& options,
                        EstimatorIdentity* identity) {
  std::unique_ptr<EstimatorClient> client = open_estimator(spec, options);
  check_estimator_options(spec, options, *client);
  try {
    client->configure(standard_config());
  } catch (const EstimatorSetupFailure&) {
  }
  *identity = client->identity();
  return client->describe();
}

CheckVerdict run_property(Property p, const std::string& spec, const EstimatorOptions& options,
                          const ConformOptions& conform) {
  CheckVerdict v;
  v.family = CheckFamily::kProperty;
  v.name = to_string(p);
  const Clock::time_point t0 = Clock::now();
  std::unique_ptr<EstimatorClient> client = open_estimator(spec, options);
  std::string first_failure;
  for (int k = 0; k < conform.property_cases; ++k) {
    const uint64_t index = static_cast<uint64_t>(k) * kPropertyCount + static_cast<uint64_t>(p) - 1;
    const Genome g = random_genome(case_seed(conform.seed, index));
    const PropertyResult r = guarded_check(p, *client, g, conform.tolerances);
    ++v.cases;
    switch (r.status) {
      case CaseStatus::kPass:
        ++v.case_passes;
        break;
      case CaseStatus::kDiscard:
        ++v.discards;
        break;
      case CaseStatus::kFail:
        if (v.failures++ == 0) {
          first_failure = "fuzz case " + std::to_string(index) + " (" + coarse_location(g) +
                          "): " + (r.finding.empty() ? "" : r.finding + ": ") + r.detail;
          v.genome = genome_to_text(g);
        }
        break;
    }
  }
  v.passed = v.failures == 0;
  v.detail = std::to_string(v.cases) + " cases: " + std::to_string(v.case_passes) + " held, " +
             std::to_string(v.discards) + " not owed (precondition), " +
             std::to_string(v.failures) + " failed";
  if (!v.passed) {
    v.detail += "; first: " + first_failure;
  }
  v.time_s = seconds_since(t0);
  return v;
}

}  // namespace

std::string ConformOptions::validate() const {
  if (property_cases < 0) {
    return "property_cases must be >= 0";
  }
  return tolerances.validate();
}

const char* to_string(CheckFamily family) {
  return family == CheckFamily::kBattery ? "battery" : "property";
}

bool ConformReport::passed() const {
  return failed_count() == 0;
}

int ConformReport::failed_count() const {
  int n = 0;
  for (const CheckVerdict& c : checks) {
    n += c.passed ? 0 : 1;
  }
  return n;
}

ConformReport run_conformance(const std::string& spec, const EstimatorOptions& options,
                              const ConformOptions& conform,
                              const std::function<void(const std::string&)>& progress) {
  if (const std::string bad = conform.validate(); !bad.empty()) {
    throw InputError("conform", bad);
  }
  ConformReport report;
  report.lblcheck_version = lblcheck_version();
  report.estimator = check_opens(spec, options, &report.estimator_identity);
  report.estimator_spec = spec;
  report.seed = conform.seed;
  report.property_cases = conform.property_cases;
  const auto note = [&](const CheckVerdict& v) {
    if (progress) {
      progress(std::string(v.passed ? "PASS " : "FAIL ") + to_string(v.family) + ": " + v.name +
               (v.passed ? "" : " -- " + v.detail));
    }
  };
  for (const std::string& name : conformance_check_names()) {
    CheckVerdict v;
    v.name = name;
    const Clock::time_point t0 = Clock::now();
    const CheckResult r = run_check(name, spec, options);
    v.passed = r.passed;
    v.detail = r.detail;
    v.time_s = seconds_since(t0);
    note(v);
    report.checks.push_back(std::move(v));
  }
  for (const Property p : all_properties()) {
    report.checks.push_back(run_property(p, spec, options, conform));
    note(report.checks.back());
  }
  return report;
}

}  // namespace lblcheck::conformance
