// Received-signal synthesis: the direct reference sum, the prepared evaluator
// shared with trigger detection, and sampling.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "acoustics/internal/signal_evaluator.h"
#include "acoustics/internal/trigger_internal.h"
#include "acoustics/signal.h"
#include "core/errors.h"

namespace lblcheck {
namespace detail {

void require_finite_arrivals(const Arrivals& arrivals, const std::string& where) {
  for (size_t i = 0; i < arrivals.size(); ++i) {
    if (!std::isfinite(arrivals[i].time_s) || !std::isfinite(arrivals[i].amplitude) ||
        !std::isfinite(arrivals[i].phase_rad)) {
      throw InputError(where, "arrivals[" + std::to_string(i) + "]",
                       "arrival time, amplitude and phase must be finite");
    }
  }
}

SignalEvaluator::SignalEvaluator(const Arrivals& arrivals, const ToneShape& shape) : shape_(shape) {
  const size_t n = arrivals.size();
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  const auto earlier = [&](int a, int b) { return arrivals[a].time_s < arrivals[b].time_s; };
  // Stable: equal times keep their input order, so the result is deterministic.
  // (Image-method lists come sorted: no sort, and no sort buffer, then.)
  if (!std::is_sorted(order_.begin(), order_.end(), earlier)) {
    std::stable_sort(order_.begin(), order_.end(), earlier);
  }
  // Arrivals at exactly the same time (the pairs at mid-water) are merged:
  // their phasors add, so a cancelling pair weighs nothing in the bounds.
  // re_, im_ hold each entry's summed complex amplitude Q R a exp(i phase)
  // until it becomes the phasor (im_ stays 0 for arrivals without a phase).
  time_s_.reserve(n);
  re_.reserve(n);
  im_.reserve(n);
  end_c_ = std::cos(shape.pi_over_ramp * shape.duration_s);
  end_s_ = std::sin(shape.pi_over_ramp * shape.duration_s);
  size_t m = 0;  // entries so far; order_[0, m) is rewritten in place
  for (size_t k = 0; k < n; ++k) {
    const int index = order_[k];
    const Arrival& a = arrivals[index];
    if (time_s_.empty() || a.time_s != time_s_.back()) {
      time_s_.push_back(a.time_s);
      re_.push_back(0.0);
      im_.push_back(0.0);
      phased_.push_back(false);
      ++m;
    }
    if (a.phase_rad == 0.0) {
      re_.back() += shape.qr * a.amplitude;
    } else {
      re_.back() += shape.qr * a.amplitude * std::cos(a.phase_rad);
      im_.back() += shape.qr * a.amplitude * std::sin(a.phase_rad);
      phased_.back() = true;
    }
    order_[m - 1] = index;  // the last of a tie is the latest begun
  }
  order_.resize(m);
  if (shape.ramp_cycles > 0) {
    ramps_.resize(m);
  }
  abs_prefix_.assign(m + 1, 0.0);
  for (size_t k = 0; k < m; ++k) {
    const double magnitude = phased_[k] ? std::hypot(re_[k], im_[k]) : std::abs(re_[k]);
    abs_prefix_[k + 1] = abs_prefix_[k] + magnitude;
  }
  // The phasors' prefix sums serve only ranges longer than kSplitAbove; a
  // shorter list turns its amplitudes into phasors as the scan reaches them
  // (a reply usually comes long before the last arrival).
  if (m > kSplitAbove) {
    make_phasors(m);
    re_prefix_.assign(m + 1, 0.0);
    im_prefix_.assign(m + 1, 0.0);
    for (size_t k = 0; k < m; ++k) {
      re_prefix_[k + 1] = re_prefix_[k] + re_[k];
      im_prefix_[k + 1] = im_prefix_[k] + im_[k];
    }
  }
}

namespace {

// (c + i s)^n by squaring: about log2(n) complex products, each adding an
// ulp or so of relative error (a carrier angle off by ~1e-15 rad).
void complex_power(double c, double s, int n, double& out_c, double& out_s) {
  double rc = 1.0, rs = 0.0;
  while (n > 0) {
    if (n & 1) {
      const double t = rc * c - rs * s;
      rs = rc * s + rs * c;
      rc = t;
    }
    n >>= 1;
    if (n > 0) {
      const double t = c * c - s * s;
      s = 2.0 * c * s;
      c = t;
    }
  }
  out_c = rc;
  out_s = rs;
}

}  // namespace

void SignalEvaluator::make_phasors(size_t upto) const {
  for (; phasors_ < upto; ++phasors_) {
    const double amp_sum = re_[phasors_];
    double c = 0.0, s = 0.0;  // of w t_i
    if (shape_.ramp_cycles > 0) {
      const double theta = shape_.pi_over_ramp * time_s_[phasors_];
      const double rc = std::cos(theta), rs = std::sin(theta);
      ramps_[phasors_] = {rc, rs, rc * end_c_ - rs * end_s_, rs * end_c_ + rc * end_s_};
      complex_power(rc, rs, 2 * shape_.ramp_cycles, c, s);
    } else {
      c = std::cos(shape_.omega_rad_s * time_s_[phasors_]);
      s = std::sin(shape_.omega_rad_s * time_s_[phasors_]);
    }
    if (!phased_[phasors_]) {
      re_[phasors_] = amp_sum * c;
      im_[phasors_] = -amp_sum * s;
    } else {  // (re + i im) exp(-i w t)
      const double amp_im = im_[phasors_];
      re_[phasors_] = amp_sum * c + amp_im * s;
      im_[phasors_] = amp_im * c - amp_sum * s;
    }
  }
}

void SignalEvaluator::know(RampAngle& angle) const {
  if (!angle.known) {
    const double theta = shape_.pi_over_ramp * angle.t_s;
    angle.c = std::cos(theta);
    angle.s = std::sin(theta);
    angle.known = true;
  }
}

void SignalEvaluator::carrier(double t_s, RampAngle& angle, double& sin_phase,
                              double& cos_phase) const {
  if (shape_.ramp_cycles > 0) {
    know(angle);
    complex_power(angle.c, angle.s, 2 * shape_.ramp_cycles, cos_phase, sin_phase);
  } else {
    sin_phase = std::sin(shape_.omega_rad_s * t_s);
    cos_phase = std::cos(shape_.omega_rad_s * t_s);
  }
}

void SignalEvaluator::phasor_sum(double t_s, const Range& range, RampAngle& angle, double& zr,
                                 double& zi) const {
  make_phasors(range.last);
  zr = 0.0;
  zi = 0.0;
  // The Hann envelope of ToneShape::envelope, its ramps' cosines as dot
  // products (the header says why).
  const double duration_s = shape_.duration_s, ramp_s = shape_.ramp_s;
  const auto add_enveloped = [&](size_t from, size_t to) {
    for (size_t k = from; k < to; ++k) {
      const double tau_s = t_s - time_s_[k];
      if (!(tau_s > 0.0) || !(tau_s < duration_s)) {
        continue;
      }
      double w = 1.0;
      if (tau_s < ramp_s) {
        know(angle);
        w = 0.5 * (1.0 - (angle.c * ramps_[k].rise_c + angle.s * ramps_[k].rise_s));
      } else if (duration_s - tau_s < ramp_s) {
        know(angle);
        w = 0.5 * (1.0 - (angle.c * ramps_[k].fall_c + angle.s * ramps_[k].fall_s));
      }
      zr += re_[k] * w;
      zi += im_[k] * w;
    }
  };
  if (range.last - range.first <= kSplitAbove) {
    add_enveloped(range.first, range.last);
  } else {
    // Arrivals on their plateau (envelope 1) are a contiguous run in time
    // order: their phasors come from prefix sums, only those on a ramp are
    // summed one by one. This is what keeps GRT-sized lists affordable.
    const double* times = time_s_.data();
    const size_t plateau_first =
        static_cast<size_t>(std::lower_bound(times + range.first, times + range.last,
                                             t_s - shape_.duration_s + shape_.ramp_s) -
                            times);
    const size_t plateau_last = static_cast<size_t>(
        std::upper_bound(times + plateau_first, times + range.last, t_s - shape_.ramp_s) - times);
    add_enveloped(range.first, plateau_first);
    zr += re_prefix_[plateau_last] - re_prefix_[plateau_first];
    zi += im_prefix_[plateau_last] - im_prefix_[plateau_first];
    add_enveloped(plateau_last, range.last);
  }
}

double SignalEvaluator::voltage(double t_s, const Range& range, RampAngle& angle, double& zr,
                                double& zi) const {
  phasor_sum(t_s, range, angle, zr, zi);
  double sin_phase = 0.0, cos_phase = 1.0;
  carrier(t_s, angle, sin_phase, cos_phase);
  return sin_phase * zr + cos_phase * zi;
}

SignalEvaluator::Value SignalEvaluator::at(double t_s, const Range& range) const {
  RampAngle angle{t_s};
  double zr = 0.0, zi = 0.0;
  const double v = voltage(t_s, range, angle, zr, zi);
  // |Z| by sqrt, not hypot: |Z| <= sum |a| is nowhere near overflow, and
  // hypot's care for it cost 4 % of a reply time.
  return {v, std::sqrt(zr * zr + zi * zi)};
}

SignalEvaluator::Value SignalEvaluator::at(double t_s, const Range& range, double ramp_cos,
                                           double ramp_sin) const {
  RampAngle angle{t_s, shape_.ramp_cycles > 0, ramp_cos, ramp_sin};
  double zr = 0.0, zi = 0.0;
  const double v = voltage(t_s, range, angle, zr, zi);
  return {v, std::sqrt(zr * zr + zi * zi)};
}

double SignalEvaluator::voltage_at(double t_s, const Range& range) const {
  RampAngle angle{t_s};
  double zr = 0.0, zi = 0.0;
  return voltage(t_s, range, angle, zr, zi);
}

SteppedRampAngle::SteppedRampAngle(const ToneShape& shape, double t0_s, double dt_s)
    : pi_over_ramp_(shape.pi_over_ramp),
      t0_s_(t0_s),
      dt_s_(dt_s),
      turn_cos_(std::cos(shape.pi_over_ramp * dt_s)),
      turn_sin_(std::sin(shape.pi_over_ramp * dt_s)),
      k_(std::numeric_limits<long>::min()) {}

void SteppedRampAngle::at(long k, double& cos_theta, double& sin_theta) {
  const long anchor_k = k - k % kExactEvery;
  if (!(k_ >= anchor_k && k_ <= k)) {
    const double theta = pi_over_ramp_ * (t0_s_ + static_cast<double>(anchor_k) * dt_s_);
    const double c = std::cos(theta), s = std::sin(theta);  // (one local: one sincos call)
    cos_ = c;
    sin_ = s;
    k_ = anchor_k;
  }
  for (; k_ < k; ++k_) {
    const double c = cos_ * turn_cos_ - sin_ * turn_sin_;
    sin_ = sin_ * turn_cos_ + cos_ * turn_sin_;
    cos_ = c;
  }
  cos_theta = cos_;
  sin_theta = sin_;
}

size_t SignalEvaluator::first_sounding_at(double t_s) const {
  const auto it = std::upper_bound(time_s_.begin(), time_s_.end(), t_s - shape_.duration_s);
  return static_cast<size_t>(it - time_s_.begin());
}

long SignalEvaluator::latest_begun(double t_s) const {
  const auto it = std::upper_bound(time_s_.begin(), time_s_.end(), t_s);
  return static_cast<long>(it - time_s_.begin()) - 1;
}

}  // namespace detail

double received_voltage(const Arrivals& arrivals, const ToneBurst& tone, double t_s) {
  require_usable_tone(tone, "received_voltage");
  detail::require_finite_arrivals(arrivals, "received_voltage");
  if (!std::isfinite(t_s)) {
    throw InputError("received_voltage", "t_s", "time must be finite");
  }
  const detail::ToneShape shape(tone);
  double v = 0.0;
  for (const Arrival& a : arrivals) {
    const double tau_s = t_s - a.time_s;
    v += a.amplitude * shape.envelope(tau_s) * std::sin(shape.omega_rad_s * tau_s + a.phase_rad);
  }
  return shape.qr * v;
}

SampledSignal sample_signal(const Arrivals& arrivals, const ToneBurst& tone, double t0_s,
                            double t1_s) {
  constexpr double kMaxSamples = 5e7;
  require_usable_tone(tone, "sample_signal");
  detail::require_finite_arrivals(arrivals, "sample_signal");
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || t1_s < t0_s) {
    throw InputError("sample_signal", "t0_s/t1_s", "need finite times with t0 <= t1");
  }
  SampledSignal out;
  out.t0_s = t0_s;
  out.dt_s = 1.0 / tone.sample_rate_hz;
  const double count = std::floor((t1_s - t0_s) * tone.sample_rate_hz * (1.0 + 1e-14)) + 1.0;
  if (count > kMaxSamples) {
    throw InputError("sample_signal", "t0_s/t1_s",
                     "more than 50 million samples requested: shorten the window");
  }
  const size_t n = static_cast<size_t>(count);
  out.voltage.resize(n);
  const detail::ToneShape shape(tone);
  const detail::SignalEvaluator evaluator(arrivals, shape);
  detail::SignalEvaluator::Range range;
  detail::SteppedRampAngle angle(shape, t0_s, out.dt_s);
  for (size_t k = 0; k < n; ++k) {
    const double t_s = t0_s + static_cast<double>(k) * out.dt_s;
    double ramp_cos = 1.0, ramp_sin = 0.0;
    angle.at(static_cast<long>(k), ramp_cos, ramp_sin);
    evaluator.advance(range, t_s, t_s);
    out.voltage[k] = evaluator.at(t_s, range, ramp_cos, ramp_sin).voltage;
  }
  return out;
}

}  // namespace lblcheck
