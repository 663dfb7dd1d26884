// Checks every subcommand shares, applied once to the whole command tree
// after the subcommands enrolled: numbers are plain decimal (no 0x16, no
// "-1" for an unsigned count that would wrap to 2^64 - 1, no inf or nan),
// and an unknown subcommand is named as such.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lblcheck::cli {

// Adds the plain-decimal checks to every numeric option of `app` and its
// subcommands (by CLI11's type name: UINT, INT, FLOAT).
void harden_number_options(CLI::App& app);

// The error for `lblcheck WORD ...` when WORD is not a subcommand, naming the
// subcommands and the nearest ones (did you mean); nullopt when argv is fine
// so far.
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, char** argv);

// The names nearest to `word` (fewest edits, within a third of its length,
// or that it begins), for "did you mean"; empty when none is near.
std::vector<std::string> closest_names(const std::string& word,
                                       const std::vector<std::string>& names);

}  // namespace lblcheck::cli
