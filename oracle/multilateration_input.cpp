// Input checks and reduction of a ping to a centred range problem. Bad pings
// are reported as messages (kInvalidInput), never thrown: the oracle runs
// beside estimators on fuzzed input.
#include <algorithm>
#include <cmath>

#include "oracle/internal/lazy_message.h"
#include "oracle/internal/multilateration_detail.h"

namespace lblcheck::mlat {
namespace {

bool finite(const Vec3& v) {
  return v.allFinite();
}

// First problem with the ping's round-trip times, or "".
std::string check_twtt(const LblConfig& config, const Ping& ping) {
  LazyMessage why;
  if (ping.twtt_s.size() != config.beacons.size()) {
    why << "twtt_s has " << ping.twtt_s.size() << " times for " << config.beacons.size()
        << " beacons";
    return why.str();
  }
  for (size_t i = 0; i < ping.twtt_s.size(); ++i) {
    const double t = ping.twtt_s[i];
    if (std::isnan(t)) continue;  // no reply
    if (std::isinf(t)) {
      why << "twtt_s[" << i << "] is infinite (use NaN for no reply)";
    } else if (t < 0.0) {
      why << "twtt_s[" << i << "] = " << t << " s is negative";
    } else if (i < config.beacons.size() && t < turnaround_of(config, i)) {
      why << "twtt_s[" << i << "] = " << t << " s is shorter than the turnaround "
          << turnaround_of(config, i) << " s (negative range)";
    } else {
      continue;
    }
    return why.str();
  }
  return {};
}

// First problem with the fixed configuration, the depth or the prior, or "".
std::string check_config(const LblConfig& config, const Ping& ping) {
  LazyMessage why;
  if (!(std::isfinite(config.sound_speed_mps) && config.sound_speed_mps > 0.0)) {
    why << "sound_speed_mps = " << config.sound_speed_mps << " must be finite and > 0";
  } else if (!(std::isfinite(config.turnaround_s) && config.turnaround_s >= 0.0)) {
    why << "turnaround_s = " << config.turnaround_s << " must be finite and >= 0";
  } else if (const auto bad = first_bad_turnaround(config)) {
    why << "beacons[" << *bad << "].turnaround_s = " << turnaround_of(config, *bad)
        << " must be finite and >= 0";
  } else if (ping.depth_m && !std::isfinite(*ping.depth_m)) {
    why << "depth_m = " << *ping.depth_m << " is not finite";
  } else if (ping.prior_pos_end_m && !finite(*ping.prior_pos_end_m)) {
    why << "prior_pos_end_m is not finite";
  } else {
    for (size_t i = 0; i < config.beacons.size(); ++i) {
      if (!finite(config.beacons[i].pos_end_m)) {
        why << "beacons[" << i << "].pos_end_m is not finite";
        break;
      }
    }
  }
  return why.str();
}

}  // namespace

std::optional<std::string> prepare_problem(const LblConfig& config, const Ping& ping,
                                           const OracleOptions& options, CentredProblem& out) {
  if (std::string why = options.validate(); !why.empty()) return "invalid options: " + why;
  if (std::string why = check_config(config, ping); !why.empty()) return why;
  if (std::string why = check_twtt(config, ping); !why.empty()) return why;

  out = CentredProblem{};
  out.dims = ping.depth_m ? 2 : 3;
  out.range_sigma_m = config.sound_speed_mps * options.timing_sigma_s;
  for (size_t i = 0; i < ping.twtt_s.size(); ++i) {
    if (std::isnan(ping.twtt_s[i])) continue;
    out.beacon_index.push_back(static_cast<int>(i));
    out.beacons_c_m.push_back(config.beacons[i].pos_end_m);
    out.ranges_m.push_back(
        range_from_twtt_m(ping.twtt_s[i], config.sound_speed_mps, turnaround_of(config, i)));
  }
  if (!out.beacons_c_m.empty()) {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& b : out.beacons_c_m) sum += b;
    out.origin_end_m = sum / static_cast<double>(out.beacons_c_m.size());
  }
  double spread_m = 0.0, longest_m = 0.0;
  for (Vec3& b : out.beacons_c_m) {
    b -= out.origin_end_m;
    spread_m = std::max(spread_m, b.norm());
  }
  for (double r : out.ranges_m) longest_m = std::max(longest_m, r);
  if (!std::isfinite(longest_m)) return "a range is not finite (twtt_s or sound speed too large)";
  // Squares of lengths enter the closed-form start: keep them far from overflow.
  constexpr double kMaxLengthM = 1e9;
  if (longest_m > kMaxLengthM || spread_m > kMaxLengthM || !out.origin_end_m.allFinite() ||
      out.origin_end_m.norm() > kMaxLengthM ||
      (ping.depth_m && std::abs(*ping.depth_m) > kMaxLengthM))
    return "ranges, depth or beacon coordinates beyond 1e9 m: not an LBL geometry";
  out.scale_m = std::max({1.0, spread_m, longest_m});
  if (ping.depth_m) out.depth_c_m = *ping.depth_m - out.origin_end_m.z();
  return std::nullopt;
}

}  // namespace lblcheck::mlat
