// `lblcheck scenario show|check`: print a scenario, validated and with every
// default filled in, as YAML; exit 2 with "file:line:column: field '...'" on
// bad input (main.cpp maps InputError to exit code 2).
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/scenario_option.h"
#include "core/atomic_file.h"
#include "core/exit_codes.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct ScenarioOptions {
  std::string scenario = "paper";
  std::string output_path;  // empty = stdout
  bool quiet = false;
};

void print_scenario(const ScenarioOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  if (!options.output_path.empty()) {
    write_file_atomic(options.output_path, scenario_to_yaml(scenario));
  } else if (!options.quiet) {
    std::cout << scenario_to_yaml(scenario);
  }
  set_exit_code(kExitOk);
}

void setup_scenario_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "scenario", "Show or check a scenario file (format: docs/scenario-format.md)");
  command->require_subcommand(1);

  auto show_options = std::make_shared<ScenarioOptions>();
  auto* show = command->add_subcommand(
      "show", "Print a scenario as YAML, validated, with every default filled in");
  add_scenario_option(*show, show_options->scenario, ScenarioDefault::kPaper);
  show->add_option("-o,--output", show_options->output_path,
                   "Write the YAML to this file (atomically) instead of stdout");
  show->callback([show_options] { print_scenario(*show_options); });

  auto check_options = std::make_shared<ScenarioOptions>();
  auto* check = command->add_subcommand(
      "check",
      "Validate a scenario file and print it as YAML; on an error print file:line:column, the "
      "field and the fix, and exit 2");
  check->add_option("file", check_options->scenario, "Scenario YAML file (or 'paper')")->required();
  check->add_flag("-q,--quiet", check_options->quiet, "Print nothing on success (exit code only)");
  check->callback([check_options] { print_scenario(*check_options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("scenario", "show or check a scenario file", setup_scenario_command);

}  // namespace lblcheck::cli
