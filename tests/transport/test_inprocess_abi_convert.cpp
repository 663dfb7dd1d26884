// LblConfig / Ping <-> the ABI structs: round trips, and the limits of ABI 1
// refused with a SetupError (or a refusal reason for a ping).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <set>

#include "core/errors.h"
#include "transport/abi_convert.h"

namespace lblcheck {
namespace {

LblConfig config_with(size_t beacons) {
  LblConfig config;
  for (size_t i = 0; i < beacons; ++i)
    config.beacons.push_back(
        {std::string("B").append(std::to_string(i)), Vec3(1.5 * i, -2.0 * i, 10 + i)});
  config.sound_speed_mps = 1490.5;
  config.turnaround_s = 0.0125;
  return config;
}

TEST(AbiConvert, ConfigRoundTrips) {
  EstimatorOptions options;
  options.seed = 77;
  options.options = {{"a", "1"}, {"stall_threshold_m", "0"}};
  const lblcheck_config packed = to_abi_config(config_with(5), options);
  EXPECT_EQ(packed.struct_size, sizeof(lblcheck_config));
  const AbiConfigContents back = from_abi_config(packed);
  ASSERT_EQ(back.config.beacons.size(), 5u);
  for (size_t i = 0; i < 5; ++i)
    EXPECT_EQ(back.config.beacons[i].pos_end_m, config_with(5).beacons[i].pos_end_m);
  EXPECT_EQ(back.config.beacons[2].id, "3");
  EXPECT_EQ(back.config.sound_speed_mps, 1490.5);
  EXPECT_EQ(back.config.turnaround_s, 0.0125);
  EXPECT_EQ(back.seed, 77u);
  EXPECT_EQ(back.options, options.options);
}

std::string setup_error(const LblConfig& config, const EstimatorOptions& options) {
  try {
    to_abi_config(config, options);
  } catch (const SetupError& e) {
    return e.what();
  }
  return "";
}

TEST(AbiConvert, ConfigsBeyondAbi1AreSetupErrors) {
  EXPECT_NE(setup_error(config_with(0), {}).find("no beacons"), std::string::npos);
  EXPECT_NE(setup_error(config_with(17), {}).find("at most 16"), std::string::npos);
  EXPECT_EQ(setup_error(config_with(16), {}), "");

  EstimatorOptions options;
  options.options[std::string(LBLCHECK_OPTION_LEN - 1, 'k')] =
      std::string(LBLCHECK_OPTION_LEN - 1, 'v');
  EXPECT_EQ(setup_error(config_with(3), options), "");  // 127 characters fit
  options.options = {{std::string(LBLCHECK_OPTION_LEN, 'k'), "1"}};
  EXPECT_NE(setup_error(config_with(3), options).find("at most 127"), std::string::npos);
  options.options = {{"k", std::string(LBLCHECK_OPTION_LEN, 'v')}};
  EXPECT_NE(setup_error(config_with(3), options).find("'k' value"), std::string::npos);
  options.options = {{"", "1"}};
  EXPECT_NE(setup_error(config_with(3), options).find("empty key"), std::string::npos);
  options.options.clear();
  for (int i = 0; i <= LBLCHECK_MAX_OPTIONS; ++i)
    options.options.emplace(std::string("k").append(std::to_string(i)), "1");
  EXPECT_NE(setup_error(config_with(3), options).find("at most 32"), std::string::npos);
}

TEST(AbiConvert, PingRoundTripsWithFlagsAndPadding) {
  Ping ping;
  ping.t_s = 12.5;
  ping.twtt_s = {0.1, std::numeric_limits<double>::quiet_NaN(), 0.3};
  ping.depth_m = 9.5;
  ping.prior_pos_end_m = Vec3(1, 2, 3);
  lblcheck_ping packed;
  std::memset(&packed, 0xab, sizeof(packed));
  ASSERT_FALSE(to_abi_ping(ping, 3, packed).has_value());
  EXPECT_EQ(packed.struct_size, sizeof(lblcheck_ping));
  EXPECT_TRUE(std::isnan(packed.twtt_s[3]));  // unused slots are "no reply", not garbage
  EXPECT_TRUE(std::isnan(packed.twtt_s[LBLCHECK_MAX_BEACONS - 1]));
  const Ping back = from_abi_ping(packed);
  EXPECT_EQ(back.t_s, 12.5);
  ASSERT_EQ(back.twtt_s.size(), 3u);
  EXPECT_EQ(back.twtt_s[2], 0.3);
  EXPECT_TRUE(std::isnan(back.twtt_s[1]));
  EXPECT_EQ(back.depth_m, 9.5);
  EXPECT_EQ(back.prior_pos_end_m, Vec3(1, 2, 3));

  ping.depth_m.reset();
  ping.prior_pos_end_m.reset();
  ASSERT_FALSE(to_abi_ping(ping, 3, packed).has_value());
  EXPECT_EQ(packed.has_depth, 0);
  EXPECT_EQ(packed.has_prior, 0);
  EXPECT_FALSE(from_abi_ping(packed).depth_m.has_value());
}

TEST(AbiConvert, PingWithAnotherBeaconCountIsRefusedWithAReason) {
  Ping ping;
  ping.twtt_s.assign(LBLCHECK_MAX_BEACONS + 3, 0.1);
  lblcheck_ping packed;
  const std::optional<std::string> refused = to_abi_ping(ping, 4, packed);
  ASSERT_TRUE(refused.has_value());
  EXPECT_NE(refused->find("19 reply times"), std::string::npos) << *refused;
}

TEST(AbiConvert, FixWithCovarianceBecomesAnOkOutcome) {
  lblcheck_fix fix{};
  fix.struct_size = sizeof(fix);
  fix.status = LBLCHECK_OK;
  fix.valid = 1;
  fix.x_m = 4;
  fix.y_m = 5;
  fix.z_m = 6;
  fix.has_covariance = 1;
  const double cov[9] = {4, 1, 0.25, 1, 3, 0.5, 0.25, 0.5, 2};  // symmetric, positive definite
  std::memcpy(fix.covariance, cov, sizeof(cov));
  std::strcpy(fix.reason, "note");
  fix.flags = LBLCHECK_FLAG_OUTLIER | LBLCHECK_FLAG_DEGRADED;
  fix.used_beacons = 0b1011;
  const FixOutcome out = from_abi_fix(fix);
  EXPECT_EQ(out.kind, FixKind::kOk);
  EXPECT_EQ(out.pos_end_m, Vec3(4, 5, 6));
  ASSERT_TRUE(out.covariance_m2.has_value());
  EXPECT_EQ((*out.covariance_m2)(0, 1), 1.0);
  EXPECT_EQ((*out.covariance_m2)(1, 2), 0.5);
  EXPECT_EQ((*out.covariance_m2)(2, 0), 0.25);
  EXPECT_EQ(out.reason, "note");
  EXPECT_EQ(out.flags, kFlagOutlier | kFlagDegraded);
  EXPECT_EQ(out.used_beacons, 0b1011u);
}

TEST(AbiConvert, FlagsBeyondTheStructSizeThePluginWroteAreNotRead) {
  // A plugin built against the previous header that sets struct_size to its
  // own sizeof: the bytes after its reason are not its fields.
  lblcheck_fix fix{};
  fix.struct_size = offsetof(lblcheck_fix, flags);
  fix.status = LBLCHECK_OK;
  fix.valid = 1;
  fix.flags = 0xdead;
  fix.used_beacons = 0xbeef;
  const FixOutcome out = from_abi_fix(fix);
  EXPECT_EQ(out.kind, FixKind::kOk) << out.reason;
  EXPECT_EQ(out.flags, 0u);
  EXPECT_EQ(out.used_beacons, 0u);
}

TEST(AbiConvert, TimingSigmaTravelsWhenTheStructHoldsIt) {
  LblConfig config = config_with(3);
  config.timing_sigma_s = 2.5e-5;
  lblcheck_config packed = to_abi_config(config, EstimatorOptions{});
  EXPECT_EQ(packed.timing_sigma_s, 2.5e-5);
  EXPECT_EQ(from_abi_config(packed).config.timing_sigma_s, 2.5e-5);
  packed.struct_size = offsetof(lblcheck_config, timing_sigma_s);  // an older caller's struct
  EXPECT_EQ(from_abi_config(packed).config.timing_sigma_s, 0.0);
}

TEST(AbiConvert, CapabilitiesAreReadWithinTheTableAndRoundTripAsBits) {
  lblcheck_estimator_api api{};
  api.struct_size = sizeof(api);
  api.capabilities = LBLCHECK_CAP_STATELESS | LBLCHECK_CAP_FLAGS | (1u << 20);  // unknown bit
  api.max_beacons = 8;
  const EstimatorCapabilities caps = capabilities_of(api);
  EXPECT_TRUE(caps.declared);
  EXPECT_TRUE(caps.stateless);
  EXPECT_TRUE(caps.flags);
  EXPECT_FALSE(caps.covariance);
  EXPECT_EQ(caps.max_beacons, 8);
  EXPECT_EQ(capability_bits(caps), LBLCHECK_CAP_STATELESS | LBLCHECK_CAP_FLAGS);
  EXPECT_EQ(declared_max_beacons(caps), 8u);
  api.struct_size = offsetof(lblcheck_estimator_api, capabilities);  // the previous table
  const EstimatorCapabilities none = capabilities_of(api);
  EXPECT_FALSE(none.declared);
  EXPECT_EQ(none.describe(), "none declared");
  EXPECT_EQ(none.max_beacons, 16);
  EXPECT_EQ(capability_bits(none), 0u);
  EXPECT_EQ(declared_max_beacons(none), 0u);
  // Only max_beacons declared still counts as a declaration.
  EXPECT_TRUE(capabilities_from_bits(0, 4).declared);
}

TEST(AbiConvert, DeclinedFixesKeepTheirKindAndNoPosition) {
  for (const auto& [status, kind] : {std::pair{LBLCHECK_NO_FIX, FixKind::kNoFix},
                                     std::pair{LBLCHECK_INVALID_INPUT, FixKind::kInvalidInput},
                                     std::pair{LBLCHECK_ERROR, FixKind::kError}}) {
    lblcheck_fix fix{};
    fix.status = status;
    fix.x_m = 1;  // stale coordinates of a declined fix are ignored
    const FixOutcome out = from_abi_fix(fix);
    EXPECT_EQ(out.kind, kind);
    EXPECT_FALSE(out.pos_end_m.has_value());
  }
}

TEST(AbiConvert, EveryFixKindHasItsOwnName) {
  std::set<std::string> names;
  for (FixKind kind : {FixKind::kOk, FixKind::kNoFix, FixKind::kInvalidInput, FixKind::kError,
                       FixKind::kCrash, FixKind::kTimeout})
    names.insert(to_string(kind));
  EXPECT_EQ(names,
            (std::set<std::string>{"OK", "NO_FIX", "INVALID_INPUT", "ERROR", "CRASH", "TIMEOUT"}));
  EXPECT_EQ(fix_kind_from_status(-1), FixKind::kError);
}

}  // namespace
}  // namespace lblcheck
