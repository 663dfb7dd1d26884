#include "cli/parse_guards.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <vector>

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

// Edits (insert, delete, substitute, swap two neighbours) from a to b: the
// optimal string alignment distance, enough to catch the typos people make.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::vector<std::string> closest_names(const std::string& word,
                                       const std::vector<std::string>& names) {
  // Within a third of the word's length (at least one edit), or a prefix.
  const size_t limit = std::max<size_t>(1, word.size() / 3);
  size_t best = limit + 1;
  std::vector<std::string> out;
  for (const std::string& name : names) {
    const bool prefix = word.size() >= 3 && name.starts_with(word);
    const size_t d = prefix ? 0 : edit_distance(word, name);
    if (d > limit) continue;
    if (d < best) best = d, out.clear();
    if (d == best) out.push_back(name);
  }
  return out;
}

void harden_number_options(CLI::App& app) {
  harden(app);
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  std::string names;
  std::vector<std::string> all;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->check_name(word)) return std::nullopt;
    names += (names.empty() ? "" : ", ") + sub->get_name();
    all.push_back(sub->get_name());
  }
  std::string guess;
  for (const std::string& name : closest_names(word, all))
    guess += (guess.empty() ? "; did you mean '" : " or '") + name + "'";
  guess += guess.empty() ? "; the" : "? The";
  return "unknown subcommand '" + word + "'" + guess + " subcommands are: " + names +
         " (lblcheck --help explains each)";
}

}  // namespace lblcheck::cli
