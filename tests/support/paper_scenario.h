// The paper's scenario, loaded once per test binary: most tests read it, none
// change it.
#pragma once

#include "scenarios/scenario.h"

namespace lblcheck::test_support {

inline const Scenario& paper() {
  static const Scenario s = load_scenario("paper");
  return s;
}

}  // namespace lblcheck::test_support
