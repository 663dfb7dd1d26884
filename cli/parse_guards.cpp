#include "cli/parse_guards.h"

#include <cctype>
#include <cstring>

namespace lblcheck::cli {
namespace {

bool all_of(const std::string& text, const char* allowed) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (std::isdigit(static_cast<unsigned char>(c)) == 0 && std::strchr(allowed, c) == nullptr) {
      return false;
    }
  }
  return true;
}

// Each value of a (possibly comma-separated) option is checked alone.
CLI::Validator plain(const char* allowed, const char* what) {
  return CLI::Validator(
      [allowed, what](std::string& value) -> std::string {
        if (all_of(value, allowed)) return {};
        return "'" + value + "' is not " + what;
      },
      "", "plain decimal number");
}

void harden(CLI::App& app) {
  static const CLI::Validator whole =
      plain("", "a whole number of 0 or more (decimal digits only)");
  static const CLI::Validator integer = plain("-+", "a whole number (decimal digits only)");
  static const CLI::Validator real =
      plain("-+.eE", "a plain decimal number such as 12.5 or 1e-3 (no hex, inf or nan)");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0 || option->get_expected_min() == 0) continue;  // flags
    const std::string type = option->get_type_name();
    if (type == "UINT") option->check(whole);
    if (type == "INT") option->check(integer);
    if (type == "FLOAT") option->check(real);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) harden(*sub);
}

}  // namespace

void harden_number_options(CLI::App& app) {
  harden(app);
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->check_name(word)) return std::nullopt;
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return "unknown subcommand '" + word + "'; the subcommands are: " + names +
         " (lblcheck --help explains each)";
}

}  // namespace lblcheck::cli
