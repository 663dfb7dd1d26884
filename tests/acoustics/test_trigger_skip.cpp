// The trigger scan's envelope skip (stretches where |Z| provably stays below
// the level are not sampled) changes no reply time: with and without it the
// scan gives the same time, bit for bit, on the paper's grid and on random
// depths, reflection coefficients and levels (the paper's 0.005, 0.010 and
// 0.013 V and random ones), and on GRT-sized jittered lists.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "acoustics/image_method.h"
#include "acoustics/internal/signal_evaluator.h"
#include "acoustics/internal/tone_shape.h"
#include "acoustics/internal/trigger_internal.h"
#include "acoustics/signal.h"

namespace lblcheck {
namespace {

bool same_answer(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) {
    return false;
  }
  return !a || std::bit_cast<std::uint64_t>(*a) == std::bit_cast<std::uint64_t>(*b);
}

// Scans `arrivals` at `level` with and without the skip, both with and
// without the lone-arrival shortcut; the counts of replies found.
int expect_skip_changes_nothing(const Arrivals& arrivals, const ToneBurst& tone, double level,
                                const std::string& what) {
  const detail::SignalEvaluator ev(arrivals, detail::ToneShape(tone));
  const double step_s = std::min(1.0 / tone.sample_rate_hz, 0.125 / tone.frequency_hz);
  const double from_s = -std::numeric_limits<double>::infinity();
  int replies = 0;
  for (bool lone : {true, false}) {
    const auto with_skip = detail::scan_for_trigger(ev, level, from_s, step_s, lone, true);
    const auto without = detail::scan_for_trigger(ev, level, from_s, step_s, lone, false);
    EXPECT_TRUE(same_answer(with_skip, without))
        << what << ", level " << level << (lone ? ", lone shortcut" : "") << ": "
        << (with_skip ? std::to_string(*with_skip) : "none") << " vs "
        << (without ? std::to_string(*without) : "none");
    replies += with_skip.has_value();
  }
  return replies;
}

TEST(TriggerSkip, PaperGridAtThePapersLevels) {
  const Waveguide water;
  const ToneBurst tone;
  const Vec3 beacons[] = {{0, 0, 10}, {100, 0, 10}, {100, 100, 10}, {0, 100, 10}};
  int replies = 0;
  for (const Vec3& b : beacons) {
    for (int ix = 0; ix < 10; ++ix) {
      for (int iy = 0; iy < 8; ++iy) {
        const Vec3 r(5 + 10 * ix, 6.25 + 12.5 * iy, 10);
        const Arrivals arrivals = image_arrivals(water, b, r, 10);
        for (double level : {0.005, 0.010, 0.013}) {
          replies += expect_skip_changes_nothing(arrivals, tone, level, "paper grid");
        }
      }
    }
  }
  EXPECT_GT(replies, 0);
}

TEST(TriggerSkip, RandomDepthsCoefficientsAndLevels) {
  std::mt19937_64 rng(1913);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ToneBurst tone;
  int replies = 0, silent = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    Waveguide water;
    water.depth_m = 5.0 + 60.0 * u(rng);
    water.surface_reflection = -1.0 + 0.6 * u(rng);
    water.bottom_reflection = 0.3 + 0.7 * u(rng);
    tone.ramp_cycles = 1 + static_cast<int>(5 * u(rng));
    const Vec3 b(300 * u(rng), 300 * u(rng), water.depth_m * u(rng));
    const Vec3 r(300 * u(rng), 300 * u(rng), water.depth_m * u(rng));
    if ((b - r).norm() < 0.5) {
      continue;
    }
    const Arrivals arrivals = image_arrivals(water, b, r, 1 + static_cast<int>(20 * u(rng)));
    const double level = trial % 4 == 0 ? 0.005 : trial % 4 == 1 ? 0.013 : 0.002 + 0.03 * u(rng);
    const int found =
        expect_skip_changes_nothing(arrivals, tone, level, "trial " + std::to_string(trial));
    replies += found;
    silent += found == 0;
  }
  EXPECT_GT(replies, 0);
  EXPECT_GT(silent, 0);  // the no-reply answer is compared too
}

TEST(TriggerSkip, JitteredGrtSizedLists) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> jitter(-3e-5, 3e-5), weight(0, 2);
  const Waveguide water;
  const ToneBurst tone;
  for (int per_ray : {3, 10, 40}) {
    Arrivals many;
    for (const Arrival& e : image_arrivals(water, Vec3(0, 0, 10), Vec3(70, 40, 12), 10)) {
      for (int k = 0; k < per_ray; ++k) {
        Arrival a = e;
        a.time_s += jitter(rng);
        a.amplitude *= weight(rng) / per_ray;
        many.push_back(a);
      }
    }
    for (double level : {0.005, 0.010, 0.013, 0.02}) {
      expect_skip_changes_nothing(many, tone, level, std::to_string(per_ray) + " per ray");
    }
  }
}

}  // namespace
}  // namespace lblcheck
