// Trigger detection: the reply time of a transponder, the first time the
// received |V(t)| reaches its trigger level, and the paper's bound on levels.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "acoustics/internal/trigger_internal.h"
#include "acoustics/signal.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

void check_trigger_inputs(const Arrivals& arrivals, const ToneBurst& tone, double level,
                          const char* where) {
  require_usable_tone(tone, where);
  if (tone.ramp_cycles < 1) {
    throw InputError(where, "signal.ramp_cycles",
                     "trigger detection needs a ramped burst (ramp_cycles >= 1): with a "
                     "rectangular window the reply time is the window's edge, not the signal's");
  }
  if (!std::isfinite(level) || level <= 0.0) {
    throw InputError(where, "level", "trigger level must be finite and > 0");
  }
  detail::require_finite_arrivals(arrivals, where);
}

// Never coarser than 1/8 carrier cycle: the scan's one-crossing-per-interval
// argument needs it, whatever sample rate the scenario asks for.
double scan_step_s(const ToneBurst& tone) {
  return std::min(1.0 / tone.sample_rate_hz, 0.125 / tone.frequency_hz);
}

TriggerResult no_reply() {
  TriggerResult r;
  r.time_s = std::numeric_limits<double>::quiet_NaN();
  return r;
}

TriggerResult reply(const Arrivals& arrivals, double time_s, int index) {
  TriggerResult r;
  r.replied = true;
  r.time_s = time_s;
  r.arrival_index = index;
  r.bounces = arrivals[index].bounces();
  return r;
}

TriggerResult scan(const Arrivals& arrivals, const ToneBurst& tone, double level, double t_start_s,
                   bool lone_shortcut) {
  const detail::SignalEvaluator evaluator(arrivals, detail::ToneShape(tone));
  const auto t = detail::scan_for_trigger(evaluator, level, t_start_s, scan_step_s(tone),
                                          lone_shortcut, lone_shortcut);
  if (!t) {
    return no_reply();
  }
  const long sorted = std::max(0L, evaluator.latest_begun(*t));
  return reply(arrivals, *t, evaluator.original_index(static_cast<size_t>(sorted)));
}

}  // namespace

std::string TriggerResult::label() const {
  if (!replied) {
    return "none";
  }
  if (bounces == 0) {
    return "direct";
  }
  return "bounce:" + std::to_string(bounces);
}

TriggerResult detect_trigger(const Arrivals& arrivals, const ToneBurst& tone, double level) {
  check_trigger_inputs(arrivals, tone, level, "detect_trigger");
  if (arrivals.empty()) {
    return no_reply();
  }
  // The earliest arrival and the start of the next one (lists need not be sorted).
  size_t first = 0;
  double next_s = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < arrivals.size(); ++i) {
    if (arrivals[i].time_s < arrivals[first].time_s) {
      next_s = arrivals[first].time_s;
      first = i;
    } else {
      next_s = std::min(next_s, arrivals[i].time_s);
    }
  }
  const detail::ToneShape shape(tone);
  const double t0_s = arrivals[first].time_s;
  const double peak = shape.qr * std::abs(arrivals[first].amplitude);
  // Until next_s only the first arrival sounds. If it crosses alone before then,
  // that is the reply; if it cannot cross before then, nothing earlier can.
  double scan_from_s = t0_s;
  if (peak < level) {
    scan_from_s = next_s;
  } else if (arrivals[first].phase_rad != 0.0) {
    // A phased carrier is not the lone burst solved below: scanned from its start.
  } else if (const auto tau_s = detail::lone_burst_crossing_s(shape, level / peak)) {
    if (t0_s + *tau_s < next_s) {
      return reply(arrivals, t0_s + *tau_s, static_cast<int>(first));
    }
    scan_from_s = next_s;
  }
  if (!std::isfinite(scan_from_s)) {
    return no_reply();
  }
  return scan(arrivals, tone, level, scan_from_s, true);
}

TriggerResult detect_trigger_by_scan(const Arrivals& arrivals, const ToneBurst& tone,
                                     double level) {
  check_trigger_inputs(arrivals, tone, level, "detect_trigger_by_scan");
  if (arrivals.empty()) {
    return no_reply();
  }
  return scan(arrivals, tone, level, -std::numeric_limits<double>::infinity(), false);
}

double trigger_level_bound(const ToneBurst& tone, double r_max_m) {
  require_usable_tone(tone, "trigger_level_bound");
  if (!std::isfinite(r_max_m) || r_max_m <= 0.0) {
    throw InputError("trigger_level_bound", "r_max_m", "r_max must be finite and > 0 (metres)");
  }
  return tone.receiver_sensitivity * tone.source_level / r_max_m;
}

}  // namespace lblcheck
