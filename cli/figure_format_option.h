// --svg: every figure a command draws is also written as SVG beside its PNG
// (vector figures for papers and slides). One flag for every subcommand.
#pragma once

#include <CLI/CLI.hpp>

namespace lblcheck::cli {

// Adds --svg to every subcommand of `app` (and their subcommands).
void add_svg_flag(CLI::App& app);

}  // namespace lblcheck::cli
