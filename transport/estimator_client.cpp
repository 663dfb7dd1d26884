#include "transport/estimator_client.h"

namespace lblcheck {

const char* to_string(FixKind kind) {
  switch (kind) {
    case FixKind::kOk:
      return "OK";
    case FixKind::kNoFix:
      return "NO_FIX";
    case FixKind::kInvalidInput:
      return "INVALID_INPUT";
    case FixKind::kError:
      return "ERROR";
    case FixKind::kCrash:
      return "CRASH";
    case FixKind::kTimeout:
      return "TIMEOUT";
    case FixKind::kSandboxViolation:
      return "SANDBOX_VIOLATION";
  }
  return "UNKNOWN";
}

}  // namespace lblcheck

namespace lblcheck {

bool link_failed(const FixOutcome& outcome) {
  return outcome.kind == FixKind::kTimeout || outcome.link != LinkStatus::kUp;
}

std::string flags_to_string(uint32_t flags) {
  std::string out;
  const auto add = [&](uint32_t bit, const char* name) {
    if ((flags & bit) == 0) return;
    if (!out.empty()) out += '|';
    out += name;
  };
  add(kFlagOutlier, "OUTLIER");
  add(kFlagAmbiguous, "AMBIGUOUS");
  add(kFlagDegraded, "DEGRADED");
  return out;
}

std::string EstimatorCapabilities::describe() const {
  if (!declared) return "none declared";
  std::string out;
  const auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!out.empty()) out += ", ";
    out += name;
  };
  add(stateless, "stateless");
  add(uses_prior, "uses prior");
  add(covariance, "covariance");
  add(no_depth, "solves without depth");
  add(flags, "flags");
  if (!out.empty()) out += ", ";
  return out + "up to " + std::to_string(max_beacons) + " beacons";
}

}  // namespace lblcheck
