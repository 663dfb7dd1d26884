// General path of trigger detection: scan V(t) sample by sample, and in any
// interval where |V| could reach the level (an endpoint above it, or a bound
// on the peak between the endpoints above it) find and refine the crossing.
// Steps of at most 1/8 carrier cycle keep |V| monotone, single-peaked or
// single-dipped within one interval, so the first crossing found there is the
// first crossing of the interval.
#include <algorithm>
#include <cmath>
#include <limits>

#include "acoustics/internal/trigger_internal.h"

namespace lblcheck::detail {
namespace {

constexpr double kTimeTolerance_s = 2e-13;
// What the scan adds, relative to sum |a|, to its bounds on |V| between
// samples, whose turned angles leave their |V| off by rounding (1e-14 of
// sum |a| at most).
constexpr double kSampleSlack = 1e-12;

using Range = SignalEvaluator::Range;

// Illinois (modified regula falsi) on g = |V| - level with g(a) < 0 <= g(b):
// superlinear, and never leaves the bracket. Returns a time with g >= 0.
double refine_crossing(const SignalEvaluator& ev, const Range& range, double level, double a,
                       double ga, double b, double gb) {
  int kept = 0;  // +1: b was kept last time, -1: a was
  for (int it = 0; it < 200 && b - a > kTimeTolerance_s; ++it) {
    double t = b - gb * (b - a) / (gb - ga);
    if (!(t > a && t < b)) {
      t = 0.5 * (a + b);
    }
    const double g = std::abs(ev.voltage_at(t, range)) - level;
    if (g >= 0.0) {
      b = t;
      gb = g;
      if (kept == -1) {
        ga *= 0.5;
      }
      kept = -1;
      if (g == 0.0) {
        break;
      }
    } else {
      a = t;
      ga = g;
      if (kept == 1) {
        gb *= 0.5;
      }
      kept = 1;
    }
  }
  return b;
}

struct Probe {
  double t_s, abs_v;
};

// Golden-section search for the peak of |V| on [a, b], stopping at the first
// probe that reaches the level. nullopt when the peak stays below it.
// |V(a)| = fa and |V(b)| = fb are known, and |V''| <= curvature on [a, b]:
// between two known points p < q, |V| <= max(|V(p)|, |V(q)|) + (q - p)^2 / 8
// times that bound (plus the caller's slack for rounding), so once the known points' largest value
// plus that margin over their widest gap is below the level, no probe can reach it and the search
// ends there. It ends with nullopt exactly where the full search would (its probes are values of
// |V|), without the iterations down to 2e-13 s that a near miss, a peak just under the level, used
// to cost.
std::optional<Probe> probe_above(const SignalEvaluator& ev, const Range& range, double level,
                                 double a, double fa, double b, double fb, double curvature,
                                 double slack) {
  constexpr double kGolden = 0.6180339887498949;
  double x1 = b - kGolden * (b - a), x2 = a + kGolden * (b - a);
  double f1 = std::abs(ev.voltage_at(x1, range)), f2 = std::abs(ev.voltage_at(x2, range));
  for (int it = 0; it < 80; ++it) {
    if (f1 >= level) {
      return Probe{x1, f1};
    }
    if (f2 >= level) {
      return Probe{x2, f2};
    }
    if (b - a <= kTimeTolerance_s) {
      break;
    }
    const double widest_gap = std::max({x1 - a, x2 - x1, b - x2});
    const double known_max = std::max({fa, f1, f2, fb});
    if (known_max + widest_gap * widest_gap / 8.0 * curvature + slack < level) {
      break;
    }
    if (f1 < f2) {
      a = x1;
      fa = f1;
      x1 = x2;
      f1 = f2;
      x2 = a + kGolden * (b - a);
      f2 = std::abs(ev.voltage_at(x2, range));
    } else {
      b = x2;
      fb = f2;
      x2 = x1;
      f2 = f1;
      x1 = b - kGolden * (b - a);
      f1 = std::abs(ev.voltage_at(x1, range));
    }
  }
  return std::nullopt;
}

// Entry j, when it starts alone (whatever still sounds has zero amplitude,
// as a cancelled pair) and crosses the level before the next entry starts:
// its crossing, solved like the first arrival's in detect_trigger. The caller
// knows nothing crossed before t_j.
std::optional<double> lone_entry_crossing(const SignalEvaluator& ev, size_t j, double level) {
  if (ev.has_phase(j)) {
    return std::nullopt;  // the lone solution is for sin(w tau): scanned instead
  }
  const double t_j = ev.time_s(j);
  if (ev.abs_sum(Range{ev.first_sounding_at(t_j), j}) != 0.0) {
    return std::nullopt;
  }
  const double peak = ev.abs_sum(Range{j, j + 1});
  if (peak < level) {
    return std::nullopt;
  }
  const auto tau_s = lone_burst_crossing_s(ev.shape(), level / peak);
  const double next_s =
      j + 1 < ev.size() ? ev.time_s(j + 1) : std::numeric_limits<double>::infinity();
  if (tau_s && t_j + *tau_s < next_s) {
    return t_j + *tau_s;
  }
  return std::nullopt;
}

// The stretch [t_s, until_s] with one arrival i on a ramp and the others on
// their plateaus (phasor sum F): there Z(t) = F + p w(t), w the ramp's
// envelope, monotone over the stretch, so |Z|^2 = |p|^2 w^2 + 2 Re(conj(F) p) w
// + |F|^2 is a quadratic in w and the first w (in the ramp's direction) at
// which |Z| reaches `below` is one of its roots. How long from t_s |Z| stays
// below it, from that root turned back into a time (w = (1 - cos)/2 inverted);
// nullopt when the numbers do not bear the argument out (the caller's bounds
// then decide). This is what spares the scan sample after sample up a ramp
// that takes a later arrival towards, but not yet to, the level.
std::optional<double> lone_ramp_safe_s(const SignalEvaluator& ev, size_t i, bool rises,
                                       double fixed_re, double fixed_im, double t_s, double until_s,
                                       double below) {
  const ToneShape& shape = ev.shape();
  const double pr = ev.phasor_re(i), pi = ev.phasor_im(i);
  const double a = pr * pr + pi * pi;
  const double b = fixed_re * pr + fixed_im * pi;
  const double c = fixed_re * fixed_re + fixed_im * fixed_im - below * below;
  const double t_i = ev.time_s(i);
  // w at the stretch's two ends, from the arrival's own time (as phasor_sum has it)
  const double w_now = shape.envelope(t_s - t_i);
  const double w_end = shape.envelope(until_s - t_i);
  if (!(a > 0.0) || !(a * w_now * w_now + 2.0 * b * w_now + c < 0.0)) {
    return std::nullopt;
  }
  const double disc = b * b - a * c;
  if (!(disc > 0.0)) {
    return std::nullopt;
  }
  // The roots without cancellation: q / a and c / q.
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  if (q == 0.0) {
    return std::nullopt;
  }
  const double r1 = q / a, r2 = c / q;
  const double w_hit = rises ? std::max(r1, r2) : std::min(r1, r2);
  if (rises ? !(w_hit > w_now) : !(w_hit < w_now)) {
    return std::nullopt;
  }
  if (rises ? w_hit >= w_end : w_hit <= w_end) {
    return until_s - t_s;  // |Z| stays below all the way
  }
  const double ramp_angle = std::acos(std::clamp(1.0 - 2.0 * w_hit, -1.0, 1.0));
  const double into_ramp_s = ramp_angle / shape.pi_over_ramp;
  const double t_hit = rises ? t_i + into_ramp_s : t_i + shape.duration_s - into_ramp_s;
  // (a relative margin: rounding in the root, the cosine and its inverse)
  return std::max(0.0, (t_hit - t_s) * (1.0 - 1e-6));
}

// How long from t_s the envelope |Z| provably stays below `level`, given
// |Z(t_s)| = envelope: the arrivals sounding at t_s keep their envelope
// phase (rising ramp, plateau, falling ramp) until the earliest of their
// phase ends and the next arrival's start. Over such a stretch the plateau
// arrivals add a constant phasor and each ramping one at most |a| times its
// largest envelope there (a rising ramp's at the stretch's end, a falling
// one's at its start), which bounds |Z| analytically; it is tried once per
// stretch (`failed_until_s` remembers one where it did not hold), and
// |Z'| <= max|w'| times the ramping arrivals' summed |a| gives a shorter
// stretch otherwise. With one arrival ramping, |Z| over the stretch is known
// exactly (lone_ramp_safe_s). Where every sounding arrival is on its plateau |Z| is
// constant, so none of the stretch's samples can cross: this is what spares
// the scan the long plateaus of the overlapping bursts of later arrivals.
double envelope_safe_s(const SignalEvaluator& ev, const Range& range, double t_s, double envelope,
                       double level, double& failed_until_s) {
  // Beyond this many sounding arrivals (GRT-sized lists) the stretch is not looked at.
  constexpr size_t kMaxBounded = 64;
  const ToneShape& shape = ev.shape();
  // A relative margin for rounding in |Z|, the envelopes and the phase boundaries.
  const double below = level * (1.0 - 1e-9);
  if (!(envelope < below) || range.last - range.first > kMaxBounded) {
    return 0.0;  // (GRT-sized lists: the caller's bound alone, no pass over the arrivals)
  }
  double until_s =
      range.last < ev.size() ? ev.time_s(range.last) : std::numeric_limits<double>::infinity();
  double ramp_abs_sum = 0.0;
  double fixed_re = 0.0, fixed_im = 0.0;  // the plateau arrivals' phasor sum
  int ramping = 0;                        // arrivals on a ramp, the last of them:
  size_t ramp_i = 0;
  bool ramp_rises = false;
  for (size_t i = range.first; i < range.last; ++i) {
    const double t_i = ev.time_s(i);
    const double tau_s = t_s - t_i;
    if (!(tau_s < shape.duration_s)) {
      continue;  // over: silent from here on
    }
    double phase_end_s;
    if (tau_s < shape.ramp_s) {
      phase_end_s = t_i + shape.ramp_s;
      ramp_abs_sum += ev.abs_sum(Range{i, i + 1});
      ++ramping, ramp_i = i, ramp_rises = true;
    } else if (tau_s < shape.duration_s - shape.ramp_s) {
      phase_end_s = t_i + shape.duration_s - shape.ramp_s;
      fixed_re += ev.phasor_re(i);
      fixed_im += ev.phasor_im(i);
    } else {
      phase_end_s = t_i + shape.duration_s;
      ramp_abs_sum += ev.abs_sum(Range{i, i + 1});
      ++ramping, ramp_i = i, ramp_rises = false;
    }
    until_s = std::min(until_s, phase_end_s);
  }
  if (!(until_s > t_s)) {
    return 0.0;
  }
  const double stretch_s = (until_s - t_s) * (1.0 - 1e-9);
  if (ramp_abs_sum == 0.0) {
    return stretch_s;
  }
  if (ramping == 1) {
    if (const auto safe_s =
            lone_ramp_safe_s(ev, ramp_i, ramp_rises, fixed_re, fixed_im, t_s, until_s, below)) {
      return std::min(stretch_s, *safe_s);
    }
  }
  const double slope_safe_s =
      std::min(stretch_s, (below - envelope) / (shape.max_envelope_slope() * ramp_abs_sum));
  if (until_s == failed_until_s) {
    return slope_safe_s;
  }
  double bound = std::hypot(fixed_re, fixed_im);
  for (size_t i = range.first; i < range.last; ++i) {
    const double tau_s = t_s - ev.time_s(i);
    if (!(tau_s < shape.duration_s)) {
      continue;
    }
    if (tau_s < shape.ramp_s) {
      bound += ev.abs_sum(Range{i, i + 1}) * shape.envelope(until_s - ev.time_s(i));
    } else if (!(tau_s < shape.duration_s - shape.ramp_s)) {
      bound += ev.abs_sum(Range{i, i + 1}) * shape.envelope(tau_s);
    }
  }
  if (bound < below) {
    return stretch_s;
  }
  failed_until_s = until_s;
  return slope_safe_s;
}

}  // namespace

std::optional<double> scan_for_trigger(const SignalEvaluator& ev, double level, double t_start_s,
                                       double step_s, bool lone_shortcut, bool plateau_skip) {
  if (ev.size() == 0 || ev.total_abs_sum() < level) {
    return std::nullopt;  // |V| <= sum |a|
  }
  const ToneShape& shape = ev.shape();
  const double t_begin = std::max(t_start_s, ev.time_s(0));
  const double t_stop = ev.time_s(ev.size() - 1) + shape.duration_s;
  if (!(t_begin < t_stop)) {
    return std::nullopt;
  }

  // Between samples |V| exceeds the larger endpoint by at most h^2/8 max|V''|,
  // with V'' = Im(e^{iwt} (-w^2 Z + 2 i w Z' + Z'')) and |Z'|, |Z''| bounded by
  // sum|a| times the envelope's slope and curvature bounds.
  const double h2_8 = step_s * step_s / 8.0;
  const double omega = shape.omega_rad_s;
  const double w1 = shape.max_envelope_slope(), w2 = shape.max_envelope_curvature();

  // The samples' ramp angle, turned from sample to sample (SteppedRampAngle).
  SteppedRampAngle angle(shape, t_begin, step_s);
  const auto sample = [&](long k, const Range& r) {
    double ramp_cos = 1.0, ramp_sin = 0.0;
    angle.at(k, ramp_cos, ramp_sin);
    return ev.at(t_begin + static_cast<double>(k) * step_s, r, ramp_cos, ramp_sin);
  };

  Range range;
  double failed_until_s = -std::numeric_limits<double>::infinity();
  ev.advance(range, t_begin, t_begin);
  SignalEvaluator::Value prev = sample(0, range);
  if (std::abs(prev.voltage) >= level) {
    return t_begin;
  }
  bool have_prev = true;
  double t_prev = t_begin;
  for (long k = 1; t_prev < t_stop; ++k) {
    const double t = t_begin + static_cast<double>(k) * step_s;
    ev.advance(range, t_prev, t);
    // Silence, or too few arrivals sounding to reach the level (|V| <= sum|a|):
    // nothing changes that before the next arrival starts, so jump to the
    // sample just before it.
    const double abs_sum = ev.abs_sum(range);
    if (range.empty() || abs_sum < level) {
      if (range.last >= ev.size()) {
        break;
      }
      if (lone_shortcut) {
        if (const auto t_lone = lone_entry_crossing(ev, range.last, level)) {
          return t_lone;
        }
      }
      const long k_next = static_cast<long>(std::floor((ev.time_s(range.last) - t_begin) / step_s));
      if (k_next > k) {
        k = k_next;
      }
      t_prev = t_begin + static_cast<double>(k) * step_s;
      have_prev = false;
      continue;
    }
    if (!have_prev) {
      prev = sample(k - 1, range);
    }
    const SignalEvaluator::Value cur = sample(k, range);
    if (std::abs(cur.voltage) >= level) {
      return refine_crossing(ev, range, level, t_prev, std::abs(prev.voltage) - level, t,
                             std::abs(cur.voltage) - level);
    }
    const double env_max = std::max(prev.envelope, cur.envelope) + h2_8 * w2 * abs_sum;
    const double curvature = omega * omega * env_max + (2.0 * omega * w1 + w2) * abs_sum;
    const double slack = kSampleSlack * abs_sum;
    if (std::max(std::abs(prev.voltage), std::abs(cur.voltage)) + h2_8 * curvature + slack >=
        level) {
      if (const auto probe = probe_above(ev, range, level, t_prev, std::abs(prev.voltage), t,
                                         std::abs(cur.voltage), curvature, slack)) {
        return refine_crossing(ev, range, level, t_prev, std::abs(prev.voltage) - level, probe->t_s,
                               probe->abs_v - level);
      }
    }
    prev = cur;
    have_prev = true;
    t_prev = t;
    // Quiet stretch: |V| <= |Z| and |Z'| <= sum|a| max|w'|, so |V| stays below
    // the level for (level - |Z|) / (sum|a| max|w'|), until a new arrival starts.
    if (cur.envelope < level) {
      const double next_start_s =
          range.last < ev.size() ? ev.time_s(range.last) : std::numeric_limits<double>::infinity();
      double safe_s = std::min((level - cur.envelope) / (w1 * abs_sum), next_start_s - t);
      if (plateau_skip) {
        safe_s =
            std::max(safe_s, envelope_safe_s(ev, range, t, cur.envelope, level, failed_until_s));
      }
      const double skip = std::floor(safe_s / step_s);
      if (skip >= 2.0) {
        k += static_cast<long>(std::min(skip, 1e12));
        t_prev = t_begin + static_cast<double>(k) * step_s;
        have_prev = false;
      }
    }
  }
  return std::nullopt;
}

}  // namespace lblcheck::detail
