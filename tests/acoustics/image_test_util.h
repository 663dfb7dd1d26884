// Shared fixtures for the oracle tests: the paper's waveguide and tone, and
// RapidCheck generators for geometry.
#pragma once

#include <rapidcheck.h>

#include <cmath>
#include <string>

#include "core/geometry.h"
#include "core/waveguide.h"
#include "acoustics/arrival.h"
#include "acoustics/signal.h"

namespace lblcheck::test {

// The paper's acoustic scenario: 20 m flat bottom, 1535 m/s, pressure-release
// surface, rigid bottom; 12 kHz, 0.01 s, three-cycle Hann ramps, Q R = 1.
inline Waveguide paper_water() {
  return Waveguide{};
}
inline ToneBurst paper_tone() {
  return ToneBurst{};
}
inline double ramp_s(const ToneBurst& tone) {
  return tone.ramp_cycles / tone.frequency_hz;
}

// A double uniform in [lo, hi] on a 2^20 grid (RapidCheck has no ranged
// double), shrinking towards lo. Fixed size: inRange otherwise narrows its
// range for the first, small-size cases.
inline rc::Gen<double> gen_uniform(double lo, double hi) {
  return rc::gen::map(rc::gen::resize(100, rc::gen::inRange(0, (1 << 20) + 1)),
                      [lo, hi](int k) { return lo + (hi - lo) * k / double(1 << 20); });
}

// Separation of two points, for the direct path.
inline double distance_m(const Vec3& a, const Vec3& b) {
  return (a - b).norm();
}

// What is wrong with `r` as the first time |V| reaches `level`, or "" if
// nothing: |V(r)| must reach the level, |V| must be below it 1 ns earlier and
// on a grid of fine_step_s from the first arrival up to then.
std::string first_crossing_problem(const Arrivals& arrivals, const ToneBurst& tone, double level,
                                   const TriggerResult& r, double fine_step_s);

// Largest |V| seen on a grid of `rate_hz` over the whole signal.
double dense_peak_abs_v(const Arrivals& arrivals, const ToneBurst& tone, double rate_hz);

}  // namespace lblcheck::test
