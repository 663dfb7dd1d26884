// Bad input never crashes: whatever the text, parse_scenario either returns
// a valid scenario or throws InputError (which the CLI turns into exit 2),
// never another exception, never undefined behaviour (run under ASan/UBSan).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "core/errors.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// Characters that matter to YAML, plus digits and letters that make keys.
const std::string kYamlAlphabet = "{}[]:,-?#&*!|>'\"%@` \n\t.0123456789eE+_abcnxyz~";

bool parses_or_refuses_cleanly(const std::string& text) {
  try {
    parse_scenario(text, "garbage.yaml");
    return true;
  } catch (const InputError& e) {
    return std::string(e.what()).rfind("garbage.yaml", 0) == 0;  // names the file
  }
}

RC_GTEST_PROP(ScenarioGarbage, MutatedPaperScenarioIsReadOrRefused, ()) {
  std::string text = builtin_paper_yaml();
  const int edits = *rc::gen::inRange(1, 8);
  for (int i = 0; i < edits; ++i) {
    const size_t at = *rc::gen::inRange<size_t>(0, text.size());
    const char ch = *rc::gen::elementOf(kYamlAlphabet);
    switch (*rc::gen::inRange(0, 3)) {
      case 0:
        text[at] = ch;
        break;
      case 1:
        text.insert(at, 1, ch);
        break;
      default:
        text.erase(at, 1);
    }
  }
  RC_ASSERT(parses_or_refuses_cleanly(text));
}

RC_GTEST_PROP(ScenarioGarbage, ArbitraryTextIsRefusedCleanly, ()) {
  const std::string text = *rc::gen::container<std::string>(rc::gen::elementOf(kYamlAlphabet));
  RC_ASSERT(parses_or_refuses_cleanly(text));
}

TEST(ScenarioGarbage, DeepNestingIsRefusedNotAStackOverflow) {
  const std::string deep = "water: " + std::string(20000, '[') + std::string(20000, ']');
  EXPECT_THROW(parse_scenario(deep, "deep.yaml"), InputError);
}

TEST(ScenarioGarbage, BinaryBytesAreRefused) {
  std::string bytes;
  for (int i = 0; i < 256; ++i) {
    bytes.push_back(static_cast<char>(i));
  }
  EXPECT_TRUE(parses_or_refuses_cleanly(bytes));
}

}  // namespace
}  // namespace lblcheck
