// Fast path of trigger detection: the crossing on a lone burst's Hann ramp.
// In carrier phase u = w tau the ramp is w(u) = (1 - cos(u / N)) / 2 over
// N = 2 ramp_cycles half-cycles, so the peak of |s| in each ramp half-cycle
// depends on ramp_cycles only: it is tabulated once per thread, and a level
// is then located by a table look-up and solved in one half-cycle.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "acoustics/internal/trigger_internal.h"

namespace lblcheck::detail {
namespace {

constexpr double kPi = std::numbers::pi;

struct RampPeaks {
  int ramp_cycles = -1;
  std::vector<double> phase_rad;  // where |s| peaks in ramp half-cycle k
  std::vector<double> value;      // the peak of |s| there (increasing with k)
};

double ramp_env(double u, double n) {
  return 0.5 * (1.0 - std::cos(u / n));
}
double ramp_env_slope(double u, double n) {
  return 0.5 * std::sin(u / n) / n;
}

// |s|' = sign * (w' sin u + w cos u) is positive then negative in each
// half-cycle (w / w' grows along the ramp), so bisection finds its one zero.
double half_cycle_peak_phase(int k, double n) {
  const double sign = (k % 2 == 0) ? 1.0 : -1.0;
  double lo = k * kPi, hi = (k + 1) * kPi;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) {
      break;
    }
    const double slope =
        sign * (ramp_env_slope(mid, n) * std::sin(mid) + ramp_env(mid, n) * std::cos(mid));
    (slope > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const RampPeaks& ramp_peaks(int ramp_cycles) {
  thread_local RampPeaks table;
  if (table.ramp_cycles == ramp_cycles) {
    return table;
  }
  const int n = 2 * ramp_cycles;
  table.phase_rad.resize(n);
  table.value.resize(n);
  for (int k = 0; k < n; ++k) {
    const double u = half_cycle_peak_phase(k, n);
    table.phase_rad[k] = u;
    table.value[k] = ramp_env(u, n) * std::abs(std::sin(u));
  }
  table.ramp_cycles = ramp_cycles;
  return table;
}

// Solves w(u) |sin u| = q on [k pi, peak], where it is increasing, by
// Halley's method (cubic convergence: the trigonometric values that give the
// first derivative give the second for free), kept inside the bracket.
double solve_on_ramp(int k, double peak_u, double q, double n) {
  const double sign = (k % 2 == 0) ? 1.0 : -1.0;
  double lo = k * kPi, hi = peak_u;
  // w(u) <= w(peak) on the bracket, so this guess is at or before the root.
  double u = lo + std::asin(std::min(1.0, q / ramp_env(peak_u, n)));
  u = std::clamp(u, lo, hi);
  for (int it = 0; it < 60; ++it) {
    const double s = sign * std::sin(u), c = sign * std::cos(u);
    const double sn = std::sin(u / n), cn = std::cos(u / n);
    const double w = 0.5 * (1.0 - cn), dw = 0.5 * sn / n, d2w = 0.5 * cn / (n * n);
    const double f = w * s - q;
    if (f == 0.0) {
      return u;
    }
    (f > 0.0 ? hi : lo) = u;
    const double d1 = dw * s + w * c;
    const double d2 = d2w * s + 2.0 * dw * c - w * s;
    const double step = 2.0 * f * d1 / (2.0 * d1 * d1 - f * d2);
    const double next = u - step;
    if (!(next >= lo && next <= hi)) {
      u = 0.5 * (lo + hi);  // Halley left the bracket: bisect instead
      continue;
    }
    // A Halley step of 1e-7 rad leaves an error far below 1e-14 rad (1e-19 s
    // at 12 kHz); the reply promises 1e-12 s.
    if (std::abs(step) <= 1e-7) {
      return next;
    }
    u = next;
  }
  return u;
}

}  // namespace

std::optional<double> lone_burst_crossing_s(const ToneShape& shape, double relative_level) {
  const double q = relative_level;
  if (!(q > 0.0 && q <= 1.0) || shape.ramp_cycles < 1) {
    return std::nullopt;
  }
  const RampPeaks& peaks = ramp_peaks(shape.ramp_cycles);
  const double n = 2.0 * shape.ramp_cycles;
  const auto it = std::lower_bound(peaks.value.begin(), peaks.value.end(), q);
  if (it != peaks.value.end()) {
    const int k = static_cast<int>(it - peaks.value.begin());
    return solve_on_ramp(k, peaks.phase_rad[k], q, n) / shape.omega_rad_s;
  }
  // Above every ramp peak: the first full-amplitude half-cycle, |sin u| = q.
  const double tau_s = (n * kPi + std::asin(q)) / shape.omega_rad_s;
  if (tau_s > shape.duration_s - shape.ramp_s) {
    return std::nullopt;  // no plateau there
  }
  return tau_s;
}

}  // namespace lblcheck::detail
