// The estimator under test as options, registered once for every subcommand
// that runs one: --estimator, --estimator-opt KEY=VALUE (repeatable),
// --in-process and --fix-timeout-s, resolved into one EstimatorUnderTest
// (transport/estimator_under_test.h) with the checks done once.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "transport/estimator_under_test.h"

namespace lblcheck::cli {

// Which estimator runs when --estimator is left out.
enum class EstimatorDefault {
  kRequired,               // --estimator must be given
  kScenarioElsePaperLike,  // the scenario's estimator, else builtin:paper-like
  kFile,                   // the one the scenario file names; none is bad input
  kPaperLike,              // builtin:paper-like
};

// What the user typed, as CLI11 fills it in.
struct EstimatorFlags {
  EstimatorDefault fallback = EstimatorDefault::kScenarioElsePaperLike;
  std::string spec;                     // --estimator; empty: the fallback
  std::vector<std::string> key_values;  // --estimator-opt
  bool in_process = false;
  double fix_timeout_s = EstimatorOptions{}.fix_timeout_s;
};

// Registers the four options, next to each other, with `fallback` in the
// --estimator help.
void add_estimator_options(CLI::App& command, EstimatorFlags& flags, EstimatorDefault fallback);

// Registers --fix-timeout-s alone (hil-serve: the vehicle connects to the
// harness, so there is no --estimator); `note` ends the help.
CLI::Option* add_fix_timeout_option(CLI::App& command, double& fix_timeout_s,
                                    const std::string& note = "");

// The estimator the flags name: --estimator, else the fallback. The
// scenario's options (named.options) go with the scenario's spec only; the
// --estimator-opt items are added after them, overriding. `seed` is
// create()'s. Throws InputError naming the flag: a malformed KEY=VALUE, no
// estimator where one is needed, an unusable deadline.
EstimatorUnderTest resolve_estimator(const EstimatorFlags& flags, const EstimatorSpec& named,
                                     uint64_t seed);

// hil-serve's link settings (no spec: the vehicle connects), checked as
// resolve_estimator checks them.
EstimatorOptions resolve_link_options(double fix_timeout_s, uint64_t seed);

}  // namespace lblcheck::cli
