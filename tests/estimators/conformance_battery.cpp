#include "tests/estimators/conformance_battery.h"

#include <exception>

#include "tests/estimators/conformance_checks.h"

namespace lblcheck::conformance {
namespace {

CheckResult fail(std::string detail) {
  return {false, std::move(detail)};
}

// prefix + n, appended (GCC 12 warns falsely, -Wrestrict, on "literal" + std::string).
std::string numbered(std::string prefix, int n) {
  return prefix.append(std::to_string(n));
}

}  // namespace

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

LblConfig standard_config() {
  LblConfig config;
  const double corners[4][2] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (int i = 0; i < 4; ++i)
    config.beacons.push_back(
        Beacon{numbered("B", i + 1), Vec3(corners[i][0], corners[i][1], kStandardBeaconDepthM)});
  config.sound_speed_mps = 1535.0;
  config.turnaround_s = 0.0;
  return config;
}

Ping exact_ping(const LblConfig& config, const Vec3& pos_end_m, bool with_depth) {
  Ping ping;
  for (const Beacon& b : config.beacons)
    ping.twtt_s.push_back(round_trip_s((pos_end_m - b.pos_end_m).norm() / config.sound_speed_mps,
                                       config.turnaround_s));
  if (with_depth) ping.depth_m = pos_end_m.z();
  return ping;
}

}  // namespace lblcheck::conformance
