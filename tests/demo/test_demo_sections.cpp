// The demo's own logic, apart from the page it writes (test_demo_cli runs
// the whole demo through the binary).
#include <gtest/gtest.h>

#include "demo/internal/demo_sections.h"
#include "scenarios/scenario.h"

namespace lblcheck::demo {
namespace {

TEST(DemoSections, LayoutCentreIsThePapersSquareCentre) {
  const Vec3 c = layout_centre_m(load_scenario("paper"));
  EXPECT_DOUBLE_EQ(c.x(), 50.0);
  EXPECT_DOUBLE_EQ(c.y(), 50.0);
}

TEST(DemoSections, LayoutCentreFollowsAnyLayout) {
  Scenario s = load_scenario("paper");
  s.beacons.resize(3);
  s.beacons[0].pos_end_m = Vec3(200.0, -40.0, 10.0);
  s.beacons[1].pos_end_m = Vec3(260.0, -40.0, 12.0);
  s.beacons[2].pos_end_m = Vec3(230.0, 20.0, 14.0);
  const Vec3 c = layout_centre_m(s);
  EXPECT_DOUBLE_EQ(c.x(), 230.0);
  EXPECT_DOUBLE_EQ(c.y(), -20.0);
  EXPECT_DOUBLE_EQ(c.z(), 12.0);
}

TEST(DemoSections, FormatsNumbersShortForProse) {
  EXPECT_EQ(fmt(50.0), "50");
  EXPECT_EQ(fmt(0.0125), "0.0125");
  EXPECT_EQ(fmt(1234.5678), "1.23e+03");
}

}  // namespace
}  // namespace lblcheck::demo
