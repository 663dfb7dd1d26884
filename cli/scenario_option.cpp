#include "cli/scenario_option.h"

namespace lblcheck::cli {

CLI::Option* add_scenario_option(CLI::App& command, std::string& scenario, ScenarioDefault kind,
                                 const std::string& use) {
  std::string help =
      "scenario: a YAML file (docs/scenario-format.md), or 'paper' (also 'builtin:paper') for "
      "the built-in paper scenario, or 'builtin:sloping_thermocline' for a sloping site with a "
      "thermocline (scenarios/examples/sloping_thermocline.yaml)";
  if (!use.empty()) help += "; " + use;
  CLI::Option* option = command.add_option("--scenario", scenario, help);
  switch (kind) {
    case ScenarioDefault::kPaper:
      scenario = "paper";
      option->capture_default_str();
      break;
    case ScenarioDefault::kRequired:
      option->required();
      break;
    case ScenarioDefault::kOptional:
      break;
  }
  return option;
}

}  // namespace lblcheck::cli
