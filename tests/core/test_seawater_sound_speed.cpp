// The sound-speed equations against their published check values, and a
// profile from a cast.
#include <gtest/gtest.h>

#include "core/seawater_sound_speed.h"

namespace lblcheck {
namespace {

TEST(SeawaterSoundSpeed, MackenzieMatchesItsPublishedCheckValue) {
  // Mackenzie (1981): 25 degC, 35 psu, 1000 m -> 1550.744 m/s.
  EXPECT_NEAR(mackenzie_sound_speed_mps(25.0, 35.0, 1000.0), 1550.744, 5e-4);
}

TEST(SeawaterSoundSpeed, UnescoMatchesTheUnescoCheckValue) {
  // UNESCO (Fofonoff and Millard 1983): S = 40 psu, T68 = 40 degC, P = 10000
  // dbar -> 1731.995 m/s. Wong and Zhu's ITS-90 coefficients take T90 =
  // T68 / 1.00024 and reproduce it to within their refit, 0.01 m/s.
  EXPECT_NEAR(unesco_sound_speed_mps(40.0, 40.0 / 1.00024, 1000.0), 1731.995, 0.01);
  // Surface sea water, 10 degC and 35 psu: the tabulated 1489.8 m/s.
  EXPECT_NEAR(unesco_sound_speed_mps(35.0, 10.0, 0.0), 1489.83, 0.01);
  // Pure water at 0 degC, 0 bar: the constant term, exactly.
  EXPECT_DOUBLE_EQ(unesco_sound_speed_mps(0.0, 0.0, 0.0), 1402.388);
}

TEST(SeawaterSoundSpeed, SaundersPressureMatchesItsCheckValue) {
  // Saunders (1981): 7321.45 m at 30 deg latitude -> 7500.00 dbar.
  EXPECT_NEAR(pressure_dbar_at_depth(7321.45, 30.0), 7500.0, 0.01);
  EXPECT_DOUBLE_EQ(pressure_dbar_at_depth(0.0, 30.0), 0.0);
  EXPECT_GT(pressure_dbar_at_depth(1000.0, 80.0), pressure_dbar_at_depth(1000.0, 0.0))
      << "gravity grows towards the poles";
}

TEST(SeawaterSoundSpeed, AProfileFromACastHoldsItsEndsToTheSurfaceAndBottom) {
  const std::vector<CtdSample> cast{{2.0, 15.0, 35.0}, {10.0, 12.0, 35.0}, {18.0, 10.0, 35.0}};
  const SoundSpeedProfile p = profile_from_ctd(cast, SoundSpeedEquation::kMackenzie, 45.0, 20.0);
  ASSERT_EQ(p.depth_m, (std::vector<double>{0.0, 2.0, 10.0, 18.0, 20.0}));
  EXPECT_DOUBLE_EQ(p.speed_mps[1], mackenzie_sound_speed_mps(15.0, 35.0, 2.0));
  EXPECT_DOUBLE_EQ(p.speed_mps[0], p.speed_mps[1]);
  EXPECT_DOUBLE_EQ(p.speed_mps[4], p.speed_mps[3]);
  EXPECT_GT(p.speed_mps[1], p.speed_mps[3]) << "warmer water above is faster";
}

TEST(SeawaterSoundSpeed, SamplesOutsideAnEquationsRangeAreNamed) {
  const auto hot = ctd_sample_problem({10.0, 35.0, 35.0}, SoundSpeedEquation::kMackenzie, 45.0);
  ASSERT_TRUE(hot.has_value());
  EXPECT_NE(hot->find("temperature_c 35"), std::string::npos) << *hot;
  EXPECT_NE(hot->find("Mackenzie"), std::string::npos);
  EXPECT_FALSE(ctd_sample_problem({10.0, 35.0, 35.0}, SoundSpeedEquation::kUnesco, 45.0));
  EXPECT_TRUE(ctd_sample_problem({10.0, 12.0, 45.0}, SoundSpeedEquation::kUnesco, 45.0));
}

}  // namespace
}  // namespace lblcheck
