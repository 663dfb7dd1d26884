#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>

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

// A host built against the previous header passes a config that ends before
// timing_sigma_s and a fix that ends before flags: the table reads and writes
// only within them.
TEST(BuiltinRegistry, TablesServeAHostBuiltAgainstThePreviousHeader) {
  const lblcheck_estimator_api* api = find_builtin("reference");
  lblcheck_config config{};
  config.struct_size = offsetof(lblcheck_config, timing_sigma_s);
  config.num_beacons = 3;
  config.sound_speed_mps = 1500;
  config.beacons[1].x_m = 100;
  config.beacons[2].y_m = 100;
  config.timing_sigma_s = std::nan("");  // past the struct: must not be read
  char error[128] = {0};
  lblcheck_estimator* self = api->create(&config, error, sizeof(error));
  ASSERT_NE(self, nullptr) << error;
  lblcheck_ping ping{};
  ping.struct_size = sizeof(ping);
  ping.num_beacons = 3;
  for (int i = 0; i < 3; ++i) {
    const double dx = 30 - config.beacons[i].x_m, dy = 40 - config.beacons[i].y_m;
    ping.twtt_s[i] = 2 * std::sqrt(dx * dx + dy * dy) / 1500;
  }
  ping.has_depth = 1;
  lblcheck_fix fix;
  std::memset(&fix, 0xab, sizeof(fix));  // the bytes past the host's struct
  fix.struct_size = offsetof(lblcheck_fix, flags);
  EXPECT_EQ(api->fix(self, &ping, &fix), LBLCHECK_OK) << fix.reason;
  EXPECT_EQ(fix.struct_size, offsetof(lblcheck_fix, flags)) << "the host's size stays";
  EXPECT_NEAR(fix.x_m, 30, 1e-6);
  EXPECT_NEAR(fix.y_m, 40, 1e-6);
  EXPECT_EQ(fix.flags, 0xababababu) << "written past the host's struct";
  EXPECT_EQ(fix.used_beacons, 0xababababu) << "written past the host's struct";
  api->destroy(self);
}

TEST(BuiltinRegistry, TheBuiltinsDeclareWhatTheyPromise) {
  EXPECT_EQ(find_builtin("reference")->capabilities,
            LBLCHECK_CAP_STATELESS | LBLCHECK_CAP_USES_PRIOR | LBLCHECK_CAP_COVARIANCE |
                LBLCHECK_CAP_NO_DEPTH | LBLCHECK_CAP_FLAGS);
  EXPECT_EQ(find_builtin("reference")->max_beacons, 16u);
  EXPECT_EQ(find_builtin("paper-like")->capabilities, LBLCHECK_CAP_STATELESS);
}

}  // namespace
}  // namespace lblcheck
