// Each subcommand lives in its own cli/cmd_*.cpp and enrols itself with one
// line: LBLCHECK_REGISTER_COMMAND(setup_fn). The setup function adds a
// CLI11 subcommand whose callback calls set_exit_code() with the result.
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
  std::string key;  // orders --help deterministically
  CommandSetup setup;
};

std::vector<CommandEntry>& command_registry();
void set_exit_code(int code);
int exit_code();

struct CommandRegistrar {
  CommandRegistrar(std::string key, CommandSetup setup) {
    command_registry().push_back({std::move(key), std::move(setup)});
  }
};

}  // namespace lblcheck::cli

#define LBLCHECK_REGISTER_COMMAND(key, setup_fn)                                 \
  static const ::lblcheck::cli::CommandRegistrar lblcheck_registrar_##setup_fn { \
    key, setup_fn                                                                \
  }
