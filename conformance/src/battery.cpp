#include "lblcheck/conformance/battery.h"

#include <exception>

#include "conformance/src/battery_checks.h"

namespace lblcheck::conformance {
Subject::Subject(std::string spec, EstimatorOptions options)
    : spec_(std::move(spec)), options_(std::move(options)) {}

EstimatorClient& Subject::client() {
  if (!client_) client_ = open_estimator(spec_, options_);
  return *client_;
}

std::unique_ptr<EstimatorClient> Subject::open_with(const EstimatorOptions& options) const {
  return open_estimator(spec_, options);
}

const std::vector<Check>& conformance_checks() {
  static const std::vector<Check> checks = make_conformance_checks();
  return checks;
}

std::vector<std::string> conformance_check_names() {
  std::vector<std::string> names;
  for (const Check& check : conformance_checks()) names.push_back(check.name);
  return names;
}

CheckResult run_check(const std::string& name, const std::string& spec,
                      const EstimatorOptions& options) {
  for (const Check& check : conformance_checks()) {
    if (check.name != name) continue;
    try {
      Subject subject(spec, options);
      return check.run(subject);
    } catch (const std::exception& e) {
      return fail(std::string("threw: ") + e.what());
    }
  }
  return fail("no such check: " + name);
}

std::vector<std::string> failing_checks(const std::string& spec, const EstimatorOptions& options) {
  std::vector<std::string> failed;
  for (const Check& check : conformance_checks())
    if (!run_check(check.name, spec, options).passed) failed.push_back(check.name);
  return failed;
}

}  // namespace lblcheck::conformance
