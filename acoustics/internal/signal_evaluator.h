// Arrivals prepared for many evaluations of V(t): sorted by time once, each
// turned into a phasor p_i = Q R a_i exp(i (phase_i - w t_i)), so that
//   V(t) = Im(exp(i w t) Z(t)),  Z(t) = sum_i p_i env(t - t_i).
// Per arrival an evaluation costs one envelope (a dot product on a ramp,
// below) instead of a sine and a cosine, and |Z(t)| is the signal's envelope, which
// the trigger scan uses to bound V between samples. All bursts have the same
// duration, so the arrivals sounding at any instant are a contiguous range.
// Arrivals with exactly equal times are merged into one entry.
//
// One sine and cosine per evaluation, however many arrivals are on a ramp:
// the ramp's angle pi (t - t_i) / ramp_s is theta(t) - theta_i with
// theta(t) = pi t / ramp_s, so each ramp's cosine is a dot product of
// (cos, sin) theta(t) with the arrival's (cos, sin) theta_i, kept from when
// its phasor was made. The carrier's angle w t is 2 ramp_cycles theta(t),
// so its (cos, sin) is that of theta(t) raised to that power.
#pragma once

#include <cstddef>
#include <vector>

#include "acoustics/arrival.h"
#include "acoustics/internal/tone_shape.h"

namespace lblcheck::detail {

class SignalEvaluator {
 public:
  // Arrivals must be finite (checked by the callers in signal.h).
  SignalEvaluator(const Arrivals& arrivals, const ToneShape& shape);

  struct Range {
    size_t first = 0, last = 0;  // [first, last) in time order
    bool empty() const { return first >= last; }
  };
  struct Value {
    double voltage = 0.0;   // V(t)
    double envelope = 0.0;  // |Z(t)| >= |V(t)|
  };

  size_t size() const { return time_s_.size(); }  // entries after merging ties
  double time_s(size_t sorted_i) const { return time_s_[sorted_i]; }
  // Index in the input of the entry's arrival (of the last of a merged tie).
  int original_index(size_t sorted_i) const { return order_[sorted_i]; }
  const ToneShape& shape() const { return shape_; }
  // The entry's phasor Q R a exp(-i w t) (its term of Z on the plateau).
  double phasor_re(size_t sorted_i) const {
    make_phasors(sorted_i + 1);
    return re_[sorted_i];
  }
  double phasor_im(size_t sorted_i) const {
    make_phasors(sorted_i + 1);
    return im_[sorted_i];
  }
  // Whether the entry has a carrier phase (Arrival::phase_rad): its burst is
  // not sin(w tau) under the envelope, so it is scanned, never solved alone.
  bool has_phase(size_t sorted_i) const { return phased_[sorted_i]; }

  // Moves `range` forward to the arrivals sounding at some instant of
  // [t_a_s, t_b_s]; calls must come with non-decreasing times.
  void advance(Range& range, double t_a_s, double t_b_s) const {
    while (range.first < size() && time_s_[range.first] + shape_.duration_s <= t_a_s) {
      ++range.first;
    }
    if (range.last < range.first) {
      range.last = range.first;
    }
    while (range.last < size() && time_s_[range.last] <= t_b_s) {
      ++range.last;
    }
  }
  // Sum of Q R |a_i| over the range: a bound on |Z| and its derivatives' scale.
  double abs_sum(const Range& range) const {
    return range.empty() ? 0.0 : abs_prefix_[range.last] - abs_prefix_[range.first];
  }
  double total_abs_sum() const { return abs_prefix_.back(); }

  // V and |Z| at t, summing `range` (which must contain every arrival sounding at t).
  Value at(double t_s, const Range& range) const;
  // The same with cos and sin of theta(t_s) = pi t_s / ramp_s given (a
  // caller stepping through evenly spaced times turns them instead of
  // computing them). Only for a ramped burst (ramp_cycles >= 1).
  Value at(double t_s, const Range& range, double ramp_cos, double ramp_sin) const;
  // at(t_s, range).voltage without the envelope (its square root).
  double voltage_at(double t_s, const Range& range) const;
  // First entry (time order) still sounding at t (its burst ends after t).
  size_t first_sounding_at(double t_s) const;
  // Index (time order) of the latest arrival that has begun by t, or -1.
  long latest_begun(double t_s) const;

 private:
  // Above this many arrivals in range, plateau arrivals are summed by prefix sums.
  static constexpr size_t kSplitAbove = 24;

  // cos and sin of theta(t) = pi t / ramp_s, computed once per evaluation
  // when some arrival is on a ramp (or the carrier needs them).
  struct RampAngle {
    double t_s;
    bool known = false;
    double c = 1.0, s = 0.0;
  };
  void know(RampAngle& angle) const;
  // V(t), leaving Z(t) = zr + i zi.
  double voltage(double t_s, const Range& range, RampAngle& angle, double& zr, double& zi) const;
  // Z(t) = zr + i zi over the range.
  void phasor_sum(double t_s, const Range& range, RampAngle& angle, double& zr, double& zi) const;
  // sin and cos of the carrier's phase w t.
  void carrier(double t_s, RampAngle& angle, double& sin_phase, double& cos_phase) const;

  ToneShape shape_;
  // Turns entries [phasors_, upto) from summed amplitudes (in re_) into phasors.
  void make_phasors(size_t upto) const;

  std::vector<double> time_s_;
  mutable std::vector<double> re_, im_;  // phasors of entries [0, phasors_), then amplitudes
  // Per entry with a phasor: cos and sin of theta at its start (rising ramp)
  // and at its end, theta_i + pi duration_s / ramp_s (falling ramp).
  struct RampStarts {
    double rise_c, rise_s, fall_c, fall_s;
  };
  mutable std::vector<RampStarts> ramps_;
  double end_c_ = 1.0, end_s_ = 0.0;  // cos and sin of pi duration_s / ramp_s
  mutable size_t phasors_ = 0;
  std::vector<double> re_prefix_, im_prefix_;  // prefix sums of the phasors
  std::vector<double> abs_prefix_;             // abs_prefix_[k] = sum of Q R |a| over the first k
  std::vector<int> order_;                     // original index of each sorted arrival
  std::vector<bool> phased_;                   // per entry: some arrival has a phase
};

// cos and sin of theta(t) = pi t / ramp_s at evenly spaced times t0 + k dt
// (k = 0, 1, ...), for SignalEvaluator::at: computed at every kExactEvery-th
// sample and turned one step per sample from there, so that rounding cannot
// build up (~1e-16 rad a turn). Sample k's angle is the same whichever
// samples were asked for before it (skipping samples changes only how many
// turns are done at once), so a scan that skips samples evaluates the others
// bit for bit as one that does not.
class SteppedRampAngle {
 public:
  SteppedRampAngle(const ToneShape& shape, double t0_s, double dt_s);
  void at(long k, double& cos_theta, double& sin_theta);

 private:
  static constexpr long kExactEvery = 16;
  double pi_over_ramp_, t0_s_, dt_s_, turn_cos_, turn_sin_;
  long k_;  // the sample cos_ and sin_ are of (none yet: below any k)
  double cos_ = 1.0, sin_ = 0.0;
};

}  // namespace lblcheck::detail
