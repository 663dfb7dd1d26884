#include <gtest/gtest.h>

#include "estimators/builtin_registry.h"

namespace lblcheck {
namespace {

TEST(BuiltinRegistry, ListsTheShippedEstimatorsSorted) {
  EXPECT_EQ(builtin_names(), (std::vector<std::string>{"paper-like", "reference"}));
}

TEST(BuiltinRegistry, EveryNameFindsAConformingTable) {
  for (const std::string& name : builtin_names()) {
    const lblcheck_estimator_api* api = find_builtin(name);
    ASSERT_NE(api, nullptr) << name;
    EXPECT_EQ(api->struct_size, sizeof(lblcheck_estimator_api));
    EXPECT_EQ(api->abi_version, LBLCHECK_ABI_VERSION);
    EXPECT_EQ(std::string(api->name), name);
    EXPECT_TRUE(api->create && api->reset && api->fix && api->destroy);
  }
}

TEST(BuiltinRegistry, UnknownNameGivesNull) {
  EXPECT_EQ(find_builtin("no-such-estimator"), nullptr);
  EXPECT_EQ(find_builtin(""), nullptr);
  EXPECT_EQ(find_builtin("Reference"), nullptr);  // names are case-sensitive
}

// A NULL config, a too-small struct and a NULL ping are refused through the
// C entry points without crashing.
TEST(BuiltinRegistry, TablesSurviveNullAndShortStructs) {
  const lblcheck_estimator_api* api = find_builtin("reference");
  char error[64] = {0};
  EXPECT_EQ(api->create(nullptr, error, sizeof(error)), nullptr);
  EXPECT_STRNE(error, "");
  lblcheck_config config{};
  config.struct_size = 4;
  EXPECT_EQ(api->create(&config, error, sizeof(error)), nullptr);
  EXPECT_NE(std::string(error).find("bytes"), std::string::npos);
  config = lblcheck_config{};
  config.struct_size = sizeof(config);
  config.num_beacons = 3;
  config.sound_speed_mps = 1500;
  config.beacons[1].x_m = 100;
  config.beacons[2].y_m = 100;
  lblcheck_estimator* self = api->create(&config, error, sizeof(error));
  ASSERT_NE(self, nullptr) << error;
  lblcheck_fix fix{};
  fix.struct_size = sizeof(fix);
  EXPECT_EQ(api->fix(self, nullptr, &fix), LBLCHECK_INVALID_INPUT);
  EXPECT_EQ(fix.valid, 0);
  EXPECT_EQ(api->fix(self, nullptr, nullptr), LBLCHECK_ERROR);
  api->destroy(self);
}

}  // namespace
}  // namespace lblcheck
