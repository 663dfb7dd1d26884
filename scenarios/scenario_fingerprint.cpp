#include "scenarios/scenario_fingerprint.h"

#include "core/fnv1a.h"

namespace lblcheck {

std::string scenario_fingerprint(const Scenario& scenario) {
  return "fnv1a64:" + fnv1a64_hex(scenario_to_yaml(scenario));
}

}  // namespace lblcheck
