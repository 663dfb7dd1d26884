// Received-signal synthesis and trigger detection: ONE implementation, fed by
// any list of arrivals (image method or Gaussian ray tracing).
//   V(t) = Q R sum_i amplitude_i s(t - time_i),  s the normalised tone burst.
#pragma once

#include <string>
#include <vector>

#include "core/waveguide.h"
#include "oracle/arrival.h"

namespace lblcheck {

// The normalised emitted tone burst s(t): sin(2 pi f t) under a Hann ramp of
// ramp_cycles carrier cycles at each end, zero outside [0, duration_s].
double tone_burst(const ToneBurst& tone, double t_s);

// Received voltage at time t (seconds after emission).
double received_voltage(const Arrivals& arrivals, const ToneBurst& tone, double t_s);

struct SampledSignal {
  double t0_s = 0.0;
  double dt_s = 0.0;
  std::vector<double> voltage;
};

// V(t) sampled at tone.sample_rate_hz over [t0_s, t1_s].
SampledSignal sample_signal(const Arrivals& arrivals, const ToneBurst& tone, double t0_s,
                            double t1_s);

struct TriggerResult {
  bool replied = false;    // false: |V| never reaches the level ("no reply")
  double time_s = 0.0;     // first time |V(t)| >= level, refined below one sample
  int arrival_index = -1;  // the latest arrival that had begun by time_s (index into arrivals)
  int bounces = 0;         // its bounce count; 0 = direct path
  std::string label() const;  // "direct", "bounce:K" or "none"
};

// First time |V(t)| reaches `level` (level > 0).
TriggerResult detect_trigger(const Arrivals& arrivals, const ToneBurst& tone, double level);

// Upper bound for the trigger level: A = R Q / r_max (paper: 0.0067 for 150 m).
double trigger_level_bound(const ToneBurst& tone, double r_max_m);

}  // namespace lblcheck
