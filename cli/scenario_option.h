// --scenario, registered once for every subcommand that reads a scenario,
// with one help text: what a scenario may be named as, then what this
// command takes from it.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace lblcheck::cli {

enum class ScenarioDefault {
  kPaper,     // the built-in paper scenario when not given
  kRequired,  // must be given
  kOptional,  // may be left out; the command then does without one
};

// Registers --scenario bound to `scenario`; `use` ends the help with what
// the command takes from it ("gives the water column"), empty for nothing.
CLI::Option* add_scenario_option(CLI::App& command, std::string& scenario, ScenarioDefault kind,
                                 const std::string& use = "");

}  // namespace lblcheck::cli
