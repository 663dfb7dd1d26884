// The emitted tone burst and the checks that make a ToneBurst usable.
#include <cmath>
#include <string>

#include "core/errors.h"
#include "acoustics/signal.h"
#include "acoustics/internal/tone_shape.h"

namespace lblcheck {

std::string tone_burst_problem(const ToneBurst& tone) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(tone.frequency_hz)) {
    return "frequency_hz must be finite and > 0";
  }
  if (!positive(tone.duration_s)) {
    return "duration_s must be finite and > 0";
  }
  if (tone.ramp_cycles < 0 || tone.ramp_cycles > kMaxRampCycles) {
    return "ramp_cycles must be in [0, " + std::to_string(kMaxRampCycles) + "]";
  }
  // Both ramps must fit in the burst (a tiny tolerance for decimal durations).
  if (2.0 * tone.ramp_cycles / tone.frequency_hz > tone.duration_s * (1.0 + 1e-12)) {
    return "the two Hann ramps (2 x ramp_cycles / frequency_hz) are longer than duration_s";
  }
  if (!std::isfinite(tone.sample_rate_hz) || tone.sample_rate_hz <= 2.0 * tone.frequency_hz) {
    return "sample_rate_hz must be finite and above the Nyquist rate 2 x frequency_hz";
  }
  if (!positive(tone.source_level)) {
    return "source_level (Q) must be finite and > 0";
  }
  if (!positive(tone.receiver_sensitivity)) {
    return "receiver_sensitivity (R) must be finite and > 0";
  }
  return {};
}

void require_usable_tone(const ToneBurst& tone, const std::string& where) {
  const std::string problem = tone_burst_problem(tone);
  if (!problem.empty()) {
    throw InputError(where, "signal", problem);
  }
}

double tone_burst(const ToneBurst& tone, double t_s) {
  require_usable_tone(tone, "tone_burst");
  if (!std::isfinite(t_s)) {
    throw InputError("tone_burst", "t_s", "time must be finite");
  }
  const detail::ToneShape shape(tone);
  return shape.envelope(t_s) * std::sin(shape.omega_rad_s * t_s);
}

}  // namespace lblcheck
