// Library options name their fields ("spacing_m"); users typed flags
// ("--spacing-m"). This says an option error in the user's words.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/errors.h"

namespace lblcheck::cli {

// "--spacing-m: spacing must be > 0" when `error` is an option error whose
// field is a flag of the subcommand that ran; else the error's own text.
std::string describe_input_error(const InputError& error, const CLI::App& app);

}  // namespace lblcheck::cli
