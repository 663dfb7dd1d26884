// solve_fix for a moving vehicle. The replies of a moving vehicle are not
// the ranges of one place, but at a given reference point the motion's share
// of each round trip is known exactly (core/vehicle_motion.h), so the solve
// iterates: take that share off the measured round trips at the current fix,
// solve the static problem of the transducer (every start, proof and
// diagnostic of the static oracle unchanged), and repeat at the new fix. At
// the fixed point the residuals are the moving model's own; the share
// changes by about |v| / c per metre, so a few rounds settle it to 1e-9 m.
#include <cmath>
#include <limits>

#include "oracle/internal/multilateration_detail.h"

namespace lblcheck {
namespace {

constexpr int kMaxRounds = 20;
constexpr double kSettledM = 1e-9;  // relative to the layout's scale (at least 1 m)

std::string motion_problem(const VehicleMotion& m) {
  if (!m.velocity_end_mps.allFinite()) return "motion: velocity_end_mps is not finite";
  if (!std::isfinite(m.heading_deg)) return "motion: heading_deg is not finite";
  if (!m.lever_arm_frd_m.allFinite()) return "motion: lever_arm_frd_m is not finite";
  return {};
}

OracleFix invalid(const std::string& why) {
  OracleFix bad;
  bad.termination = OracleTermination::kInvalidInput;
  bad.message = "invalid input: " + why;
  return bad;
}

double layout_scale_m(const LblConfig& config) {
  double scale_m = 1.0;
  for (const Beacon& a : config.beacons)
    for (const Beacon& b : config.beacons)
      scale_m = std::max(scale_m, (a.pos_end_m - b.pos_end_m).norm());
  return scale_m;
}

void shift(OracleFix& fix, const Vec3& by_m) {
  fix.pos_end_m += by_m;
  if (fix.mirror_pos_end_m) *fix.mirror_pos_end_m += by_m;
}

}  // namespace

Ping mlat::static_equivalent_ping(const LblConfig& config, const Ping& ping,
                                  const Vec3& ref_end_m) {
  const VehicleMotion& m = *ping.motion;
  const Vec3 arm_m = lever_arm_end_m(m);
  Ping out = ping;
  out.motion.reset();
  if (out.depth_m) *out.depth_m += arm_m.z();
  if (out.prior_pos_end_m) *out.prior_pos_end_m += arm_m;
  if (!m.moving()) return out;
  for (size_t b = 0; b < out.twtt_s.size() && b < config.beacons.size(); ++b) {
    if (!Ping::is_reply(out.twtt_s[b])) continue;
    const double turnaround_s = turnaround_of(config, b);
    const RoundTripLegs legs = straight_line_legs(config.beacons[b].pos_end_m, ref_end_m, m,
                                                  config.sound_speed_mps, turnaround_s);
    const double motion_share_s =
        legs.twtt_s(turnaround_s) - round_trip_s(legs.out_s, turnaround_s);
    out.twtt_s[b] -= motion_share_s;
  }
  return out;
}

OracleFix solve_fix(const LblConfig& config, const Ping& ping, const OracleOptions& options) {
  if (!ping.motion || ping.motion->is_static())
    return mlat::solve_static_fix(config, ping, options);
  const VehicleMotion& m = *ping.motion;
  if (const std::string why = motion_problem(m); !why.empty()) return invalid(why);
  // The first round: the transducer's depth and prior, no motion share yet.
  Ping first = ping;
  first.motion->velocity_end_mps = Vec3::Zero();
  OracleFix fix = mlat::solve_static_fix(
      config, mlat::static_equivalent_ping(config, first, Vec3::Zero()), options);
  if (fix.termination == OracleTermination::kInvalidInput) return fix;
  if (!(m.velocity_end_mps.norm() < config.sound_speed_mps))
    return invalid("motion: the vehicle's speed must be below the sound speed");
  const Vec3 arm_m = lever_arm_end_m(m);
  const double settled_m = kSettledM * layout_scale_m(config);
  for (int round = 0; round < kMaxRounds && fix.usable && m.moving(); ++round) {
    const Vec3 ref_end_m = fix.pos_end_m - arm_m;
    OracleFix next = mlat::solve_static_fix(
        config, mlat::static_equivalent_ping(config, ping, ref_end_m), options);
    const bool settled = next.usable && (next.pos_end_m - fix.pos_end_m).norm() <= settled_m;
    next.iterations += fix.iterations;
    fix = std::move(next);
    if (settled) break;
  }
  if (fix.usable) shift(fix, -arm_m);
  return fix;
}

}  // namespace lblcheck
