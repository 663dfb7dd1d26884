#include "tests/acoustics/image_test_util.h"

#include <algorithm>

#include "acoustics/signal.h"

namespace lblcheck::test {

std::string first_crossing_problem(const Arrivals& arrivals, const ToneBurst& tone, double level,
                                   const TriggerResult& r, double fine_step_s) {
  if (!r.replied) {
    return "no reply";
  }
  if (std::abs(received_voltage(arrivals, tone, r.time_s)) < level * (1 - 1e-9)) {
    return "|V| is below the level at the reply time";
  }
  if (std::abs(received_voltage(arrivals, tone, r.time_s - 1e-9)) >= level) {
    return "|V| already reached the level 1 ns before the reply";
  }
  double t0 = r.time_s;
  for (const Arrival& a : arrivals) {
    t0 = std::min(t0, a.time_s);
  }
  for (double t = t0; t < r.time_s - 1e-9; t += fine_step_s) {
    if (std::abs(received_voltage(arrivals, tone, t)) >= level) {
      return "an earlier crossing at t = " + std::to_string(t);
    }
  }
  return {};
}

double dense_peak_abs_v(const Arrivals& arrivals, const ToneBurst& tone, double rate_hz) {
  double t0 = arrivals.front().time_s, t1 = t0;
  for (const Arrival& a : arrivals) {
    t0 = std::min(t0, a.time_s);
    t1 = std::max(t1, a.time_s + tone.duration_s);
  }
  ToneBurst dense = tone;
  dense.sample_rate_hz = rate_hz;
  const SampledSignal s = sample_signal(arrivals, dense, t0, t1);
  double peak = 0.0;
  for (double v : s.voltage) {
    peak = std::max(peak, std::abs(v));
  }
  return peak;
}

}  // namespace lblcheck::test
