// libFuzzer target: scenario YAML text through parse_scenario (never LoadAll
// directly: yaml-cpp loops on some inputs, parse_scenario guards against that).
// Bad input must be an InputError; anything else escaping, or a crash, is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.h"
#include "scenarios/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lblcheck::Scenario scenario = lblcheck::parse_scenario(text, "fuzz");
    // A scenario that parsed must also serialise and parse back.
    (void)lblcheck::parse_scenario(lblcheck::scenario_to_yaml(scenario), "fuzz-roundtrip");
  } catch (const lblcheck::InputError&) {
    // bad input, reported: the expected outcome for most inputs
  }
  return 0;
}
