// `lblcheck --help` lists each subcommand on one line (its registered
// summary); the subcommand's own --help keeps its whole description.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli/command_registry.h"

namespace lblcheck::cli {

class SummaryFormatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    std::string summary = command_summary(sub->get_name());
    if (summary.empty()) summary = sub->get_description();
    std::string line = "  " + sub->get_name();
    const std::size_t column = get_column_width();
    line += line.size() < column ? std::string(column - line.size(), ' ') : std::string("  ");
    return line + summary + "\n";
  }
};

}  // namespace lblcheck::cli
