// Received-signal synthesis and trigger detection: ONE implementation, fed by
// any list of arrivals (image method or Gaussian ray tracing).
//   V(t) = Q R sum_i amplitude_i s_i(t - time_i),  s the normalised tone burst
// (its carrier advanced by the arrival's phase_rad, 0 for image and GRT rays).
#pragma once

#include <string>
#include <vector>

#include "acoustics/arrival.h"
#include "core/waveguide.h"

namespace lblcheck {

// Ramps longer than this are not a burst; the cap bounds internal tables.
inline constexpr int kMaxRampCycles = 1000;

// What makes `tone` unusable (non-finite or non-positive frequency, duration,
// Q or R; ramps longer than the burst; a sample rate at or below Nyquist), or
// an empty string when it is usable.
std::string tone_burst_problem(const ToneBurst& tone);
// Throws InputError(where, "signal", problem) when tone_burst_problem is not empty.
void require_usable_tone(const ToneBurst& tone, const std::string& where);

// The normalised emitted tone burst s(t): sin(2 pi f t) under a Hann ramp of
// ramp_cycles carrier cycles at each end, zero outside [0, duration_s].
double tone_burst(const ToneBurst& tone, double t_s);

// Received voltage at time t (seconds after emission). Direct sum over the
// arrivals: the reference definition the faster paths are tested against.
double received_voltage(const Arrivals& arrivals, const ToneBurst& tone, double t_s);

struct SampledSignal {
  double t0_s = 0.0;
  double dt_s = 0.0;
  std::vector<double> voltage;
};

// V(t) sampled at tone.sample_rate_hz over [t0_s, t1_s]: samples t0 + k dt
// for k = 0 .. floor((t1 - t0) / dt). Arrivals need not be sorted; they are
// sorted once and only those sounding at a sample are summed. Throws
// InputError for non-finite times, t1 < t0 or more than 50 million samples.
SampledSignal sample_signal(const Arrivals& arrivals, const ToneBurst& tone, double t0_s,
                            double t1_s);

struct TriggerResult {
  bool replied = false;       // false: |V| never reaches the level ("no reply")
  double time_s = 0.0;        // first time |V(t)| >= level, refined below one sample
                              // (to 1e-12 s); NaN when there is no reply
  int arrival_index = -1;     // the latest arrival that had begun by time_s (index into arrivals)
  int bounces = 0;            // its bounce count; 0 = direct path
  std::string label() const;  // "direct", "bounce:K" or "none"
};

// First time |V(t)| reaches `level` (level > 0, volts as V). The signal is
// scanned at tone.sample_rate_hz (never coarser than 1/8 carrier cycle) and
// every sample interval in which |V| could exceed the level is searched, so a
// crossing whose peak falls between two samples is not missed; the crossing
// is then refined to 1e-12 s. Fast path: when the first arrival sounds alone
// until it crosses (the usual case below the trigger bound), the crossing is
// solved on its ramp almost in closed form; so is a later arrival that starts
// alone after a stretch where nothing could cross. Arrivals need not be sorted.
// Needs ramp_cycles >= 1 (a rectangular window's reply time is its edge).
// Throws InputError for a non-positive or non-finite level, an unusable tone
// or a non-finite arrival.
TriggerResult detect_trigger(const Arrivals& arrivals, const ToneBurst& tone, double level);

// The general scan alone, without the lone-arrival fast paths: the same
// answer (to 1e-12 s), exposed so tests and benchmarks can compare the paths.
TriggerResult detect_trigger_by_scan(const Arrivals& arrivals, const ToneBurst& tone, double level);

// Upper bound for the trigger level: A = R Q / r_max (paper: 0.0067 for 150 m).
// Throws InputError unless r_max_m is finite and > 0.
double trigger_level_bound(const ToneBurst& tone, double r_max_m);

}  // namespace lblcheck
