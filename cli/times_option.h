// --times, registered once for every subcommand that times replies (sweep,
// mission, hil-serve), with one help text; `table`'s --model takes the same
// arr: form and says it with arrivals_times_help().
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace lblcheck::cli {

// What arr: takes (docs/bellhop.md "In").
std::string arrivals_times_help();

// Registers --times bound to `times` (its default shown).
CLI::Option* add_times_option(CLI::App& command, std::string& times);

}  // namespace lblcheck::cli
