// lblcheck: thin command-line layer over the libraries. Subcommands enrol
// themselves (see command_registry.h); this file only parses and maps
// exceptions to the exit-code contract of core/exit_codes.h.
#include <algorithm>
#include <iostream>

#include "cli/command_registry.h"
#include "cli/figure_format_option.h"
#include "cli/help_format.h"
#include "cli/log_output.h"
#include "cli/option_errors.h"
#include "cli/parse_guards.h"
#include "core/build_version.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "core/invocation.h"

namespace lblcheck::cli {

std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

std::string command_summary(const std::string& name) {
  for (const CommandEntry& e : command_registry())
    if (e.key == name) return e.summary;
  return {};
}

namespace {
int g_exit_code = kExitOk;
}
void set_exit_code(int code) {
  g_exit_code = code;
}
int exit_code() {
  return g_exit_code;
}

}  // namespace lblcheck::cli

int main(int argc, char** argv) {
  using namespace lblcheck;
  record_invocation(argc, argv);
  CLI::App app{
      "lblcheck: verification and bug-hunting harness for LBL (long baseline acoustic) position "
      "estimators.\nFrame: x east, y north, z depth down, metres; times in seconds.\n"
      "Exit codes: 0 ran and found nothing wrong, 1 ran and found failures, 2 bad usage or bad "
      "input, 3 internal error.",
      "lblcheck"};
  app.require_subcommand(1);
  app.formatter(std::make_shared<cli::SummaryFormatter>());
  app.footer("lblcheck SUBCOMMAND --help explains a subcommand and its options.");
  app.set_version_flag("--version", std::string("lblcheck ") + build_version());
  auto& registry = cli::command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.key < b.key; });
  for (const auto& entry : registry) entry.setup(app);
  cli::add_verbosity_flags(app);
  cli::add_svg_flag(app);
  cli::harden_number_options(app);
  if (const auto why = cli::unknown_subcommand(app, argc, argv)) {
    std::cerr << "lblcheck: error: " << *why << "\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "lblcheck: error: " << cli::describe_input_error(e, app) << "\n";
    return kExitBadInput;
  } catch (const SetupError& e) {
    std::cerr << "lblcheck: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "lblcheck: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return cli::exit_code();
}
