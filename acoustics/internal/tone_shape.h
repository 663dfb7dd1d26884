// The tone burst's shape in the form the synthesis and trigger code evaluate
// per arrival per sample: inline, precomputed constants, no validation (the
// public functions in signal.h validate the ToneBurst first).
#pragma once

#include <cmath>
#include <numbers>

#include "core/waveguide.h"

namespace lblcheck::detail {

struct ToneShape {
  double omega_rad_s = 0.0;   // carrier 2 pi f
  double duration_s = 0.0;    // burst length
  double ramp_s = 0.0;        // Hann ramp length at each end: ramp_cycles / f
  double pi_over_ramp = 0.0;  // pi / ramp_s (0 without a ramp)
  double qr = 1.0;            // source level Q times receiver sensitivity R
  int ramp_cycles = 0;

  explicit ToneShape(const ToneBurst& tone)
      : omega_rad_s(2.0 * std::numbers::pi * tone.frequency_hz),
        duration_s(tone.duration_s),
        ramp_s(tone.ramp_cycles / tone.frequency_hz),
        pi_over_ramp(tone.ramp_cycles > 0 ? std::numbers::pi / ramp_s : 0.0),
        qr(tone.source_level * tone.receiver_sensitivity),
        ramp_cycles(tone.ramp_cycles) {}

  // Hann envelope w(tau), tau seconds after the burst starts: a raised cosine
  // over ramp_s at each end, 1 between, 0 outside [0, duration_s].
  double envelope(double tau_s) const {
    if (!(tau_s > 0.0) || !(tau_s < duration_s)) {
      return 0.0;
    }
    if (tau_s < ramp_s) {
      return 0.5 * (1.0 - std::cos(pi_over_ramp * tau_s));
    }
    const double to_end_s = duration_s - tau_s;
    if (to_end_s < ramp_s) {
      return 0.5 * (1.0 - std::cos(pi_over_ramp * to_end_s));
    }
    return 1.0;
  }

  // Bounds on |w'| (1/s) and |w''| (1/s^2), used to bound V between samples.
  double max_envelope_slope() const { return 0.5 * pi_over_ramp; }
  double max_envelope_curvature() const { return 0.5 * pi_over_ramp * pi_over_ramp; }
};

}  // namespace lblcheck::detail
