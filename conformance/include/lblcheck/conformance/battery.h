// The estimator conformance battery: named checks that any estimator, over
// any transport, must pass. Enrol one with a single line (gtest.h):
//   LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");
// or run a check as a function to assert that a broken estimator fails it.
//
// Every check uses the paper's geometry (standard_config(), cases.h): a 100 m
// square, a beacon at each corner at 10 m depth, 1535 m/s, no turnaround;
// pings carry the depth. "Exact" pings are reply times computed from the true
// position. The whole-fix checks are the fuzz properties (properties.h) on
// hand-picked genomes: one judgement for the battery and the fuzzer.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/ping.h"
#include "lblcheck/conformance/cases.h"
#include "lblcheck/conformance/verdict.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance {

// Exact fixes must land within this distance of the truth.
inline constexpr double kExactToleranceM = 1e-3;

// What a check runs against: a client (opened on first use) and the means to
// open another with extra options (needed to test option handling).
class Subject {
 public:
  Subject(std::string spec, EstimatorOptions options);
  EstimatorClient& client();
  std::unique_ptr<EstimatorClient> open_with(const EstimatorOptions& options) const;
  const EstimatorOptions& options() const { return options_; }

 private:
  std::string spec_;
  EstimatorOptions options_;
  std::unique_ptr<EstimatorClient> client_;
};

struct Check {
  std::string name;  // e.g. "exact fix at the centre"
  std::function<CheckResult(Subject&)> run;
};

// Every check, in a fixed order.
const std::vector<Check>& conformance_checks();
std::vector<std::string> conformance_check_names();

// Runs the named check against a fresh client; an exception is a failure
// (its message in the detail), an unknown name too.
CheckResult run_check(const std::string& name, const std::string& spec,
                      const EstimatorOptions& options = {});

// Names of the checks that fail (running them all, in order).
std::vector<std::string> failing_checks(const std::string& spec,
                                        const EstimatorOptions& options = {});

}  // namespace lblcheck::conformance
