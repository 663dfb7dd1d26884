// Test plugin `gives_up_flagged`: builtin:reference behind a consistency
// gate of its own. Replies that fit the fix worse than the gate (3 range
// sigmas of the stated timing noise, at least 2 cm) are retried without the
// worst one, and a retry that fits is returned flagged OUTLIER, as it
// should be. When the retry misfits too, the code meant to decline; instead
// it returns what it started from, the replying beacons' centroid at the
// depth reading, still OK and still flagged OUTLIER from the first attempt.
//
// Where it shows: only where no reply is an outlier and yet the replies do
// not meet: replies of a moving vehicle, or timed by clocks that disagree.
// Exact replies fit (no gate), noisy ones within their stated noise, and
// one late reply is set aside correctly.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr double kGateFloorM = 0.02;

class GivesUpFlagged {
 public:
  static std::unique_ptr<GivesUpFlagged> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<GivesUpFlagged>();
    self->config_ = config;
    const double sigma_m = config.timing_sigma_s * config.sound_speed_mps;
    self->gate_m_ = std::max(kGateFloorM, 3.0 * (std::isfinite(sigma_m) ? sigma_m : 0.0));
    lblcheck_config own_gate = config;  // the reference's own outlier logic off: this gate rules
    if (own_gate.num_options < LBLCHECK_MAX_OPTIONS) {
      lblcheck_option& option = own_gate.options[own_gate.num_options++];
      std::strcpy(option.key, "outlier_rms_m");
      std::strcpy(option.value, "1e6");
    }
    if (!self->reference_.open(own_gate, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (out.status != LBLCHECK_OK || !out.valid) return;
    int worst = -1;
    if (rms_m(ping, out, &worst) <= gate_m_ || worst < 0) return;
    lblcheck_ping without = ping;
    without.twtt_s[worst] = NAN;
    lblcheck_fix retry = out;
    reference_.reference_fix(without, retry);
    if (retry.status == LBLCHECK_OK && retry.valid && rms_m(without, retry, nullptr) <= gate_m_) {
      out = retry;
      out.flags |= LBLCHECK_FLAG_OUTLIER;
      return;
    }
    // THE DEFECT: this was to be a decline; the start point goes out as a fix.
    out.flags |= LBLCHECK_FLAG_OUTLIER;
    out.has_covariance = 0;
    out.used_beacons = 0;
    double x = 0.0, y = 0.0;
    int n = 0;
    for (uint32_t b = 0; b < ping.num_beacons; ++b)
      if (std::isfinite(ping.twtt_s[b]))
        x += config_.beacons[b].x_m, y += config_.beacons[b].y_m, ++n;
    out.x_m = x / n;
    out.y_m = y / n;
    if (ping.has_depth) out.z_m = ping.depth_m;
  }

 private:
  double rms_m(const lblcheck_ping& ping, const lblcheck_fix& at, int* worst) const {
    double sum_m2 = 0.0, largest_m = -1.0;
    int n = 0;
    for (uint32_t b = 0; b < ping.num_beacons; ++b) {
      if (!std::isfinite(ping.twtt_s[b])) continue;
      const lblcheck_beacon& p = config_.beacons[b];
      const double range_m =
          0.5 * (ping.twtt_s[b] - config_.beacon_turnaround_s[b]) * config_.sound_speed_mps;
      const double r = std::hypot(at.x_m - p.x_m, at.y_m - p.y_m, at.z_m - p.z_m) - range_m;
      sum_m2 += r * r;
      ++n;
      if (std::fabs(r) > largest_m) {
        largest_m = std::fabs(r);
        if (worst != nullptr) *worst = static_cast<int>(b);
      }
    }
    return n > 0 ? std::sqrt(sum_m2 / n) : 0.0;
  }

  lblcheck_config config_{};
  double gate_m_ = kGateFloorM;
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(GivesUpFlagged, "gives_up_flagged")
