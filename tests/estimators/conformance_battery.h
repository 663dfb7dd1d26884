// The estimator conformance battery: named checks that any estimator, over
// any transport, must pass. Enrol one with a single line (conformance.h):
//   LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");
// or run a check as a function to assert that a broken estimator fails it.
//
// Every check uses the paper's geometry (standard_config()): a 100 m square,
// a beacon at each corner at 10 m depth, 1535 m/s, no turnaround; pings carry
// the depth. "Exact" pings are reply times computed from the true position.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/ping.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance {

// Depth of the standard beacons (the paper's mid-water column).
inline constexpr double kStandardBeaconDepthM = 10.0;

// Exact fixes must land within this distance of the truth.
inline constexpr double kExactToleranceM = 1e-3;

struct CheckResult {
  bool passed = false;
  std::string detail;  // what failed, where (or a summary when passed)
};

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

// The paper's square (see the top of this file).
LblConfig standard_config();
// Exact reply times for a vehicle at pos_end_m; the depth is included when asked.
Ping exact_ping(const LblConfig& config, const Vec3& pos_end_m, bool with_depth = true);

}  // namespace lblcheck::conformance
