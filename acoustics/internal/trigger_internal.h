// Pieces of trigger detection shared between the trigger_*.cpp files (not public API).
#pragma once

#include <optional>
#include <string>

#include "acoustics/arrival.h"
#include "acoustics/internal/signal_evaluator.h"
#include "acoustics/internal/tone_shape.h"

namespace lblcheck::detail {

// Throws InputError(where, "arrivals[i]", ...) for a non-finite time or amplitude.
void require_finite_arrivals(const Arrivals& arrivals, const std::string& where);

// A lone burst a s(tau), |a| Q R = 1: the first tau (s after the burst starts)
// at which |s(tau)| reaches relative_level (in (0, 1]). The crossing lies on
// the rising ramp or on the first full-amplitude half-cycle after it; it is
// found from a per-ramp table of half-cycle peaks and solved by safeguarded
// Newton iteration in that half-cycle. nullopt when relative_level > 1 or the
// burst has no plateau half-cycle to reach it in.
std::optional<double> lone_burst_crossing_s(const ToneShape& shape, double relative_level);

// The general scan over a prepared signal from t_start_s (clamped to the first
// arrival) in steps of step_s (at most 1/8 carrier cycle): the first time
// |V| >= level, refined to 1e-12 s, or nullopt when |V| never reaches it.
// With lone_shortcut, an arrival that starts alone after a stretch where
// nothing could cross is solved like a lone burst instead of scanned (a
// "bounce:K" reply at a level the direct path cannot reach).
// With plateau_skip, stretches where the envelope provably stays below the
// level (its arrivals on their plateaus, or ramping too little to reach it)
// are skipped whole: only samples that cannot cross are skipped, so the
// answer is the same, bit for bit, as without it.
std::optional<double> scan_for_trigger(const SignalEvaluator& evaluator, double level,
                                       double t_start_s, double step_s, bool lone_shortcut,
                                       bool plateau_skip);

}  // namespace lblcheck::detail
