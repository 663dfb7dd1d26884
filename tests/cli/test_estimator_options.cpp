// --estimator, --estimator-opt, --in-process and --fix-timeout-s as one
// registration: what a command line resolves to, whose options go with
// which spec, and errors that name the flag the user typed.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cli/estimator_options.h"
#include "core/errors.h"

namespace lblcheck::cli {
namespace {

// Parses `args` (after the program name) into flags registered with `fallback`.
EstimatorFlags parse(EstimatorDefault fallback, std::vector<std::string> args) {
  CLI::App app{"test"};
  EstimatorFlags flags;
  add_estimator_options(app, flags, fallback);
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app.parse(args);
  return flags;
}

EstimatorSpec scenario_names(const std::string& spec, std::map<std::string, std::string> options) {
  return EstimatorSpec{spec, std::move(options)};
}

std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(EstimatorOptions, EveryFlagLandsInTheResolvedEstimator) {
  const EstimatorFlags flags =
      parse(EstimatorDefault::kScenarioElsePaperLike,
            {"--estimator", "exec:./nav --stdio", "--estimator-opt", "gate_m=5", "--estimator-opt",
             "mode=a=b", "--in-process", "--fix-timeout-s", "0.25"});
  const EstimatorUnderTest e =
      resolve_estimator(flags, scenario_names("builtin:x", {{"k", "v"}}), 7);
  EXPECT_EQ(e.spec, "exec:./nav --stdio");
  // The scenario's options belong to the scenario's estimator, not to this one.
  const std::map<std::string, std::string> want{{"gate_m", "5"}, {"mode", "a=b"}};
  EXPECT_EQ(e.options.options, want);
  EXPECT_EQ(e.options.seed, 7u);
  EXPECT_DOUBLE_EQ(e.options.fix_timeout_s, 0.25);
  EXPECT_TRUE(e.options.in_process);
  EXPECT_EQ(e.transport(), TransportKind::kExec);
}

TEST(EstimatorOptions, TheScenariosEstimatorComesWithItsOptionsAndTheFlagsOverrideThem) {
  const EstimatorFlags flags =
      parse(EstimatorDefault::kScenarioElsePaperLike, {"--estimator-opt", "gate_m=9"});
  const EstimatorUnderTest e = resolve_estimator(
      flags, scenario_names("builtin:reference", {{"gate_m", "1"}, {"a", "2"}}), 1);
  EXPECT_EQ(e.spec, "builtin:reference");
  const std::map<std::string, std::string> want{{"a", "2"}, {"gate_m", "9"}};
  EXPECT_EQ(e.options.options, want);
  EXPECT_DOUBLE_EQ(e.options.fix_timeout_s, 1.0);  // the documented default
  EXPECT_FALSE(e.options.in_process);
}

TEST(EstimatorOptions, EachFallbackPicksItsEstimator) {
  EXPECT_EQ(resolve_estimator(parse(EstimatorDefault::kScenarioElsePaperLike, {}), {}, 1).spec,
            "builtin:paper-like");
  EXPECT_EQ(resolve_estimator(parse(EstimatorDefault::kPaperLike, {}), {}, 1).spec,
            "builtin:paper-like");
  // demo's default is fixed: a scenario's estimator does not replace it.
  EXPECT_EQ(
      resolve_estimator(parse(EstimatorDefault::kPaperLike, {}), scenario_names("builtin:r", {}), 1)
          .spec,
      "builtin:paper-like");
  EXPECT_EQ(
      resolve_estimator(parse(EstimatorDefault::kFile, {}), scenario_names("lib/x.so", {}), 1).spec,
      "lib/x.so");
  const std::string none = input_error_of(
      [] { resolve_estimator(parse(EstimatorDefault::kFile, {}), EstimatorSpec{}, 1); });
  EXPECT_NE(none.find("--estimator"), std::string::npos) << none;
  EXPECT_NE(none.find("the file names no estimator"), std::string::npos) << none;
}

TEST(EstimatorOptions, ARequiredEstimatorIsAParseErrorWhenLeftOut) {
  EXPECT_THROW(parse(EstimatorDefault::kRequired, {}), CLI::RequiredError);
  EXPECT_EQ(parse(EstimatorDefault::kRequired, {"--estimator", "builtin:reference"}).spec,
            "builtin:reference");
}

TEST(EstimatorOptions, AMalformedKeyValueNamesTheFlagAndQuotesTheItem) {
  for (const std::string bad : {"novalue", "=5"}) {
    const EstimatorFlags flags =
        parse(EstimatorDefault::kScenarioElsePaperLike, {"--estimator-opt", bad});
    const std::string why = input_error_of([&] { resolve_estimator(flags, {}, 1); });
    EXPECT_NE(why.find("--estimator-opt"), std::string::npos) << why;
    EXPECT_NE(why.find("expected KEY=VALUE, got '" + bad + "'"), std::string::npos) << why;
  }
  // An empty value is a value.
  const EstimatorFlags empty =
      parse(EstimatorDefault::kScenarioElsePaperLike, {"--estimator-opt", "k="});
  EXPECT_EQ(resolve_estimator(empty, {}, 1).options.options.at("k"), "");
}

TEST(EstimatorOptions, AnUnusableDeadlineNamesTheFlag) {
  for (const std::string bad : {"0", "-1", "inf", "nan"}) {
    const EstimatorFlags flags =
        parse(EstimatorDefault::kScenarioElsePaperLike, {"--fix-timeout-s", bad});
    const std::string why = input_error_of([&] { resolve_estimator(flags, {}, 1); });
    EXPECT_NE(why.find("--fix-timeout-s"), std::string::npos) << bad << ": " << why;
    EXPECT_NE(why.find("> 0 s"), std::string::npos) << why;
    const std::string link = input_error_of([&] { resolve_link_options(std::stod(bad), 1); });
    EXPECT_NE(link.find("--fix-timeout-s"), std::string::npos) << bad << ": " << link;
  }
  const EstimatorOptions hil = resolve_link_options(2.0, 9);
  EXPECT_DOUBLE_EQ(hil.fix_timeout_s, 2.0);
  EXPECT_EQ(hil.seed, 9u);
}

TEST(EstimatorOptions, TheHelpSaysWhereTheDefaultComesFrom) {
  const auto help_of = [](EstimatorDefault fallback) {
    CLI::App app{"test"};
    EstimatorFlags flags;
    add_estimator_options(app, flags, fallback);
    return app.help();
  };
  const std::string sweep = help_of(EstimatorDefault::kScenarioElsePaperLike);
  EXPECT_NE(sweep.find("builtin:NAME | PATH.so | exec:COMMAND | tcp://HOST:PORT"),
            std::string::npos)
      << sweep;
  EXPECT_NE(sweep.find("(default: the scenario's, else builtin:paper-like)"), std::string::npos);
  EXPECT_NE(sweep.find("--estimator-opt"), std::string::npos);
  EXPECT_NE(sweep.find("--in-process"), std::string::npos);
  EXPECT_NE(sweep.find("--fix-timeout-s"), std::string::npos);
  EXPECT_NE(help_of(EstimatorDefault::kFile).find("(default: the file's)"), std::string::npos);
  EXPECT_NE(help_of(EstimatorDefault::kPaperLike).find("TEXT=builtin:paper-like"), std::string::npos);
}

TEST(EstimatorOptions, FixTimeoutAloneCarriesItsNote) {
  CLI::App app{"test"};
  double timeout_s = 2.0;
  add_fix_timeout_option(app, timeout_s, "; also per set-point");
  const std::string help = app.help();
  EXPECT_NE(help.find("also per set-point"), std::string::npos) << help;
  EXPECT_NE(help.find("FLOAT=2"), std::string::npos) << help;
  EXPECT_EQ(app.get_options().size(), 2u);  // --help and --fix-timeout-s
}

}  // namespace
}  // namespace lblcheck::cli
