// Trigger detection over random geometries, levels and arrival lists.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "tests/acoustics/image_test_util.h"

namespace lblcheck {
namespace {

rc::Gen<double> gen_log_level(double lo, double hi) {
  return rc::gen::map(test::gen_uniform(std::log(lo), std::log(hi)),
                      [](double x) { return std::exp(x); });
}

// Any depths, so later arrivals often overlap the direct one: the fast path
// (lone first arrival) must agree with the general scan whenever it is taken,
// and both must return the first crossing.
RC_GTEST_PROP(TriggerProperties, FastPathAgreesWithTheScan, ()) {
  const Waveguide water = test::paper_water();
  const Vec3 s(*test::gen_uniform(0, 100), *test::gen_uniform(0, 100), *test::gen_uniform(0, 20));
  const Vec3 r(*test::gen_uniform(0, 100), *test::gen_uniform(0, 100), *test::gen_uniform(0, 20));
  RC_PRE(test::distance_m(s, r) > 0.5);
  const Arrivals arrivals = image_arrivals(water, s, r, *rc::gen::inRange(0, 11));
  const ToneBurst tone = test::paper_tone();
  const double level = *gen_log_level(1e-4, 0.05);
  const TriggerResult fast = detect_trigger(arrivals, tone, level);
  const TriggerResult scan = detect_trigger_by_scan(arrivals, tone, level);
  RC_ASSERT(fast.replied == scan.replied);
  if (!fast.replied) {
    return;
  }
  RC_ASSERT(std::abs(fast.time_s - scan.time_s) <= 1e-11);
  RC_ASSERT(fast.label() == scan.label());
  RC_ASSERT(test::first_crossing_problem(arrivals, tone, level, fast, 2e-7) == "");
}

// The paper's geometry: everything at mid-water inside the 100 x 100 m square,
// so r <= 141.4 m < r_max = 150 m. Any level below the bound R Q / r_max is
// reached on the direct arrival's rising ramp: odd pairs cancel and the first
// even pair arrives long after the ramp. (Off mid-water a surface reflection
// arriving within the ramp can cancel the direct path, so this is a property
// of the paper's geometry, not of every geometry.)
RC_GTEST_PROP(TriggerProperties, BelowTheBoundTheReplyIsOnTheDirectRamp, ()) {
  const Vec3 s(*test::gen_uniform(0, 100), *test::gen_uniform(0, 100), 10.0);
  const Vec3 r(*test::gen_uniform(0, 100), *test::gen_uniform(0, 100), 10.0);
  RC_PRE(test::distance_m(s, r) > 0.5);
  const ToneBurst tone = test::paper_tone();
  const double bound = trigger_level_bound(tone, 150.0);
  const double level = bound * *test::gen_uniform(1e-6, 1.0 - 1e-6);
  const Arrivals arrivals = image_arrivals(test::paper_water(), s, r, 10);
  const TriggerResult reply = detect_trigger(arrivals, tone, level);
  const double direct_s = test::distance_m(s, r) / 1535.0;
  RC_ASSERT(reply.label() == std::string("direct"));
  RC_ASSERT(reply.time_s > direct_s);
  RC_ASSERT(reply.time_s <= direct_s + test::ramp_s(tone));
}

// A GRT-like list: hundreds of weighted contributions scattered around each
// eigen-ray time, unsorted. The scan must still return the first crossing.
RC_GTEST_PROP(TriggerProperties, ManyArrivalsGiveTheFirstCrossing, ()) {
  const Vec3 s(0, 0, 10);
  const Vec3 r(*test::gen_uniform(5, 140), 0.0, *test::gen_uniform(1, 19));
  const Arrivals eigen = image_arrivals(test::paper_water(), s, r, 4);
  const int per_ray = *rc::gen::inRange(10, 80);
  Arrivals many;
  for (const Arrival& e : eigen) {
    for (int k = 0; k < per_ray; ++k) {
      Arrival a = e;
      a.time_s += *test::gen_uniform(-3e-5, 3e-5);
      a.amplitude *= 2.0 * *test::gen_uniform(0.0, 1.0) / per_ray;
      many.push_back(a);
    }
  }
  const ToneBurst tone = test::paper_tone();
  const double level = *gen_log_level(1e-3, 0.05);
  const TriggerResult reply = detect_trigger(many, tone, level);
  const TriggerResult scan = detect_trigger_by_scan(many, tone, level);
  RC_ASSERT(reply.replied == scan.replied);
  if (!reply.replied) {
    return;
  }
  RC_ASSERT(std::abs(reply.time_s - scan.time_s) <= 1e-11);
  RC_ASSERT(test::first_crossing_problem(many, tone, level, reply, 1e-6) == "");
  // The reported arrival has begun and nothing later has.
  RC_ASSERT(many[reply.arrival_index].time_s <= reply.time_s);
}

}  // namespace
}  // namespace lblcheck
