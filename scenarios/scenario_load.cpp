// load_scenario: a file path, or the name of a scenario compiled into lblcheck.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/errors.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// A scenario is a few kilobytes, a replay of 10,000 recorded pings about
// 2 MiB. Parsed YAML takes about 70 times its size in memory, so the cap
// keeps any file it admits under about 300 MB (and `--scenario /dev/zero` or
// a mistaken data file from exhausting memory).
constexpr std::uintmax_t kMaxScenarioBytes = 4u << 20;

std::string read_scenario_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw InputError(path, "",
                     "no such scenario file; give a YAML file path, or 'paper' for the built-in "
                     "scenario");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(path, "", "not a regular file; give a YAML scenario file");
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxScenarioBytes) {
    throw InputError(path, "",
                     ec ? "cannot read the scenario file's size: " + ec.message()
                        : "scenario file is too large: " + std::to_string(size >> 20) +
                              " MiB, over the 4 MiB a scenario may be (a replay of 10,000 pings "
                              "is about 2 MiB); split it into several files");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) {
    throw InputError(path, "", "cannot read the scenario file; check its permissions");
  }
  return text.str();
}

}  // namespace

Scenario load_scenario(const std::string& spec) {
  constexpr std::string_view kBuiltinPrefix = "builtin:";
  std::string builtin_name;
  if (spec == "paper") {
    builtin_name = spec;
  } else if (spec.rfind(kBuiltinPrefix, 0) == 0) {
    builtin_name = spec.substr(kBuiltinPrefix.size());
  }
  if (builtin_name == "paper") {
    return parse_scenario(builtin_paper_yaml(), "builtin:paper");
  }
  if (builtin_name == "sloping_thermocline") {
    return parse_scenario(builtin_sloping_thermocline_yaml(), "builtin:sloping_thermocline");
  }
  if (!builtin_name.empty()) {
    throw InputError(spec, "",
                     "unknown built-in scenario; the built-ins are 'paper' and "
                     "'sloping_thermocline'");
  }
  return parse_scenario(read_scenario_file(spec), spec);
}

}  // namespace lblcheck
