#include "cli/estimator_options.h"

#include <map>

#include "core/errors.h"

namespace lblcheck::cli {
namespace {

constexpr const char* kPaperLike = "builtin:paper-like";

// The flag the user typed for a field of EstimatorUnderTest.
std::string flag_for(const std::string& field) {
  if (field == "fix_timeout_s") return "--fix-timeout-s";
  return field;
}

void require_usable(const EstimatorUnderTest& estimator) {
  if (const std::optional<FieldProblem> bad = estimator.problem())
    throw InputError(flag_for(bad->field), bad->message);
}

std::string estimator_help(EstimatorDefault fallback) {
  std::string kinds =
      "estimator under test: builtin:NAME | PATH.so | exec:COMMAND | tcp://HOST:PORT";
  switch (fallback) {
    case EstimatorDefault::kScenarioElsePaperLike:
      return kinds + " (default: the scenario's, else builtin:paper-like)";
    case EstimatorDefault::kFile:
      return kinds + " (default: the file's)";
    case EstimatorDefault::kRequired:
    case EstimatorDefault::kPaperLike:
      break;
  }
  return kinds;
}

}  // namespace

void add_estimator_options(CLI::App& command, EstimatorFlags& flags, EstimatorDefault fallback) {
  flags.fallback = fallback;
  CLI::Option* spec = command.add_option("--estimator", flags.spec, estimator_help(fallback));
  if (fallback == EstimatorDefault::kRequired) spec->required();
  if (fallback == EstimatorDefault::kPaperLike) {
    flags.spec = kPaperLike;
    spec->capture_default_str();
  }
  command.add_option("--estimator-opt", flags.key_values,
                     "estimator option KEY=VALUE, given to its create() (repeatable)");
  command.add_flag("--in-process", flags.in_process,
                   "load a shared-library estimator into this process (fast; a crash kills "
                   "lblcheck)");
  add_fix_timeout_option(command, flags.fix_timeout_s);
}

CLI::Option* add_fix_timeout_option(CLI::App& command, double& fix_timeout_s,
                                    const std::string& note) {
  return command
      .add_option("--fix-timeout-s", fix_timeout_s,
                  "per-fix deadline of out-of-process estimators (s): no answer in time is "
                  "TIMEOUT" +
                      note)
      ->capture_default_str();
}

EstimatorUnderTest resolve_estimator(const EstimatorFlags& flags, const EstimatorSpec& named,
                                     uint64_t seed) {
  EstimatorUnderTest estimator;
  const bool named_by_file = flags.spec.empty();
  if (!named_by_file) {
    estimator.spec = flags.spec;
  } else if (!named.spec.empty() && flags.fallback != EstimatorDefault::kRequired) {
    estimator.spec = named.spec;
  } else if (flags.fallback == EstimatorDefault::kScenarioElsePaperLike ||
             flags.fallback == EstimatorDefault::kPaperLike) {
    estimator.spec = kPaperLike;
  } else if (flags.fallback == EstimatorDefault::kFile) {
    throw InputError("--estimator", "the file names no estimator: give --estimator SPEC");
  } else {
    throw InputError("--estimator", "required");
  }
  // The file's options belong to the file's estimator, not to another one.
  if (named_by_file) estimator.options.options = named.options;
  add_key_values(flags.key_values, "--estimator-opt", estimator.options.options);
  estimator.options.seed = seed;
  estimator.options.fix_timeout_s = flags.fix_timeout_s;
  estimator.options.in_process = flags.in_process;
  require_usable(estimator);
  return estimator;
}

EstimatorOptions resolve_link_options(double fix_timeout_s, uint64_t seed) {
  EstimatorUnderTest link;
  link.options.seed = seed;
  link.options.fix_timeout_s = fix_timeout_s;
  require_usable(link);
  return link.options;
}

}  // namespace lblcheck::cli
