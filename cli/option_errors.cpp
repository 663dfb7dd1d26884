#include "cli/option_errors.h"

#include <algorithm>
#include <map>

namespace lblcheck::cli {
namespace {

// Fields whose flag is not their name with dashes.
const std::map<std::string, std::string>& renamed_fields() {
  static const std::map<std::string, std::string> renamed{
      {"trigger_level", "--trigger-v"},
      {"estimator_spec", "--estimator"},
      {"estimator_options", "--estimator-opt"},
      {"out_dir", "--output"},
      {"floor_m", "--tolerance-m"},
      {"k_sigma", "--tolerance-k"},
  };
  return renamed;
}

// The flag a field comes from: its name with dashes ("refine_levels" ->
// "--refine-levels"), if the subcommand that ran has such an option.
std::string flag_for_field(const std::string& field, const CLI::App& app) {
  const auto renamed = renamed_fields().find(field);
  std::string flag = "--" + field;
  if (renamed != renamed_fields().end()) flag = renamed->second;
  std::replace(flag.begin(), flag.end(), '_', '-');
  for (const CLI::App* sub : app.get_subcommands()) {
    if (sub->get_option_no_throw(flag) != nullptr) return flag;
    const std::string deeper = flag_for_field(field, *sub);
    if (!deeper.empty()) return deeper;
  }
  return {};
}

}  // namespace

std::string describe_input_error(const InputError& error, const CLI::App& app) {
  if (!error.is_option()) return error.what();
  const std::string flag = flag_for_field(error.field(), app);
  return flag.empty() ? error.what() : flag + ": " + error.message();
}

}  // namespace lblcheck::cli
