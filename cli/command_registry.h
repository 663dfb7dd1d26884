// Each subcommand lives in its own cli/cmd_*.cpp and enrols itself with one
// line: LBLCHECK_REGISTER_COMMAND(name, summary, setup_fn). The summary is its
// line in `lblcheck --help`; the setup function adds a CLI11 subcommand (its
// description the whole paragraph, shown by `lblcheck NAME --help`) whose
// callback calls set_exit_code() with the result.
// cli/ sources are compiled straight into the executable, so the static
// registrars are never dropped by the linker.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace lblcheck::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

struct CommandEntry {
  std::string key;      // the subcommand's name; orders --help deterministically
  std::string summary;  // one line for `lblcheck --help`
  CommandSetup setup;
};

std::vector<CommandEntry>& command_registry();
// The summary registered for subcommand `name`, empty if none.
std::string command_summary(const std::string& name);
void set_exit_code(int code);
int exit_code();

struct CommandRegistrar {
  CommandRegistrar(std::string key, std::string summary, CommandSetup setup) {
    command_registry().push_back({std::move(key), std::move(summary), std::move(setup)});
  }
};

}  // namespace lblcheck::cli

#define LBLCHECK_REGISTER_COMMAND(key, summary, setup_fn)                        \
  static const ::lblcheck::cli::CommandRegistrar lblcheck_registrar_##setup_fn { \
    key, summary, setup_fn                                                       \
  }
