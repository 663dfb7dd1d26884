// --scenario registered once: one help text, the three kinds of default.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cli/scenario_option.h"

namespace lblcheck::cli {
namespace {

struct Parsed {
  std::string scenario;
  std::string help;
};

Parsed parse(ScenarioDefault kind, std::vector<std::string> args, const std::string& use = "") {
  CLI::App app{"test"};
  Parsed out;
  out.scenario = "unset";
  add_scenario_option(app, out.scenario, kind, use);
  out.help = app.help();
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app.parse(args);
  return out;
}

TEST(ScenarioOption, PaperIsTheDefaultWhereThereIsOne) {
  const Parsed p = parse(ScenarioDefault::kPaper, {});
  EXPECT_EQ(p.scenario, "paper");
  EXPECT_NE(p.help.find("TEXT=paper"), std::string::npos) << p.help;
  EXPECT_EQ(parse(ScenarioDefault::kPaper, {"--scenario", "s.yaml"}).scenario, "s.yaml");
}

TEST(ScenarioOption, ARequiredScenarioIsAParseErrorWhenLeftOut) {
  EXPECT_THROW(parse(ScenarioDefault::kRequired, {}), CLI::RequiredError);
  EXPECT_EQ(parse(ScenarioDefault::kRequired, {"--scenario", "paper"}).scenario, "paper");
}

TEST(ScenarioOption, AnOptionalScenarioStaysAsTheCommandHadIt) {
  EXPECT_EQ(parse(ScenarioDefault::kOptional, {}).scenario, "unset");
}

TEST(ScenarioOption, OneHelpTextEndedByWhatTheCommandTakes) {
  const std::string base = parse(ScenarioDefault::kRequired, {"--scenario", "x"}).help;
  const std::string with_use =
      parse(ScenarioDefault::kRequired, {"--scenario", "x"}, "gives the water column").help;
  for (const std::string& help : {base, with_use}) {
    EXPECT_NE(help.find("a YAML file"), std::string::npos) << help;
    EXPECT_NE(help.find("'paper'"), std::string::npos) << help;
    EXPECT_NE(help.find("builtin:paper"), std::string::npos) << help;
  }
  EXPECT_EQ(base.find("water column"), std::string::npos);
  EXPECT_NE(with_use.find("; gives the water column"), std::string::npos) << with_use;
}

}  // namespace
}  // namespace lblcheck::cli
