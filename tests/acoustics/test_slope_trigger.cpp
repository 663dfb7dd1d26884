// SlopeGrtModel::trigger refines only the reflection sequences that can
// sound before the trigger: its reply must be exactly detect_trigger on
// every eigen-ray's arrival, at levels where the direct path, a bounce or
// nothing triggers.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "acoustics/signal.h"
#include "acoustics/slope_grt.h"

namespace lblcheck {
namespace {

// The example thermocline site (scenarios/examples/sloping_thermocline.yaml).
Waveguide thermocline_site() {
  Waveguide w;
  w.sound_speed.depth_m = {0.0, 15.0, 25.0, 50.0};
  w.sound_speed.speed_mps = {1530.0, 1530.0, 1490.0, 1490.0};
  const BottomPlane plane{30.0, 0.15, 0.02};
  w.bathymetry = Bathymetry{{}, plane};
  w.depth_m = plane.depth0_m;
  w.surface_reflection = -1.0;
  w.bottom_reflection = 1.0;
  return w;
}

TEST(SlopeGrtTrigger, IsTheTriggerOnEveryArrival) {
  const Waveguide w = thermocline_site();
  const ToneBurst tone;
  std::map<std::string, int> labels;
  for (const Vec3& s : {Vec3(0.0, 0.0, 10.0), Vec3(100.0, 100.0, 10.0)}) {
    const SlopeGrtModel model(w, s, 900.0, 10);
    for (double x = 5.0; x < 100.0; x += 15.0) {
      for (double y = 5.0; y < 100.0; y += 15.0) {
        const Vec3 r(x, y, 10.0);
        const Arrivals all = model.arrivals(r);
        for (const double level : {0.005, 0.01, 0.013, 0.03}) {
          const TriggerResult want = detect_trigger(all, tone, level);
          const TriggerResult got = model.trigger(r, tone, level);
          ASSERT_EQ(got.replied, want.replied) << r.transpose() << " at " << level;
          ++labels[want.label()];
          if (!want.replied) continue;
          // Bit for bit: the same arrivals sound before the reply.
          EXPECT_EQ(got.time_s, want.time_s) << r.transpose() << " at " << level;
          EXPECT_EQ(got.bounces, want.bounces) << r.transpose() << " at " << level;
        }
      }
    }
  }
  // The grid exercises the direct path, bounces and silence.
  EXPECT_GT(labels["direct"], 0);
  EXPECT_GT(labels["bounce:1"], 0);
  EXPECT_GT(labels["bounce:2"], 0);
  EXPECT_GT(labels["none"], 0);
}

}  // namespace
}  // namespace lblcheck
