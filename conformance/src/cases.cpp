// Layouts and vehicle positions of the generators (see genome.h for the genes).
#include "lblcheck/conformance/cases.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "conformance/src/random_stream.h"
#include "core/straight_line_times.h"

namespace lblcheck::conformance {
namespace {

// Square corners first (paper order: counter-clockwise from lower-left), then
// edge midpoints for 5..8 beacons.
std::vector<Vec3> square_layout(int n, double side_m, double z_m) {
  const double c[8][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0}, {1, 0.5}, {0.5, 1}, {0, 0.5}};
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.emplace_back(c[i][0] * side_m, c[i][1] * side_m, z_m);
  return out;
}

}  // namespace

double NormalStream::next() {
  const double u1 = std::max(unit(state_), 1e-300), u2 = unit(state_);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Case build_case(const Genome& g) {
  Case c;
  const int kind = static_cast<int>(g[kLayoutKind]);
  const int n = std::clamp(static_cast<int>(g[kBeaconCount]), 3, 8);
  double side = g[kBaselineM];
  // Large baseline: 2 to 17 km, so that every range stays under the 100 km
  // an acoustic LBL reply can come from (estimators may refuse longer ones).
  if (kind == 3) side = 2000.0 + 3.0 * side;
  const double bz = g[kBeaconDepthM];
  uint64_t s = static_cast<uint64_t>(g[kLayoutSeed]) * 2654435761ull + 17;
  std::vector<Vec3> pos;
  // Each draw is a statement of its own: the order in which a call's
  // arguments are evaluated is unspecified (GCC goes right to left, clang
  // left to right), and the same seed must give the same layout from every
  // compiler. y is drawn before x, the order the cases were first made in.
  if (kind == 1) {
    for (int i = 0; i < n; ++i) {
      const double y = unit(s) * side;
      const double x = unit(s) * side;
      pos.emplace_back(x, y, bz);
    }
  } else if (kind == 2) {
    // Near-collinear: along x, off the line by at most 2 % of the side.
    for (int i = 0; i < n; ++i)
      pos.emplace_back(side * i / (n - 1), side * 0.02 * (unit(s) - 0.5), bz);
  } else {
    pos = square_layout(n, side, bz);
  }
  const double jitter = g[kLayoutJitter] * 0.2 * side;
  if (kind != 1 && jitter > 0) {
    for (Vec3& p : pos) {
      const double dy = (unit(s) - 0.5) * jitter;
      const double dx = (unit(s) - 0.5) * jitter;
      p += Vec3(dx, dy, 0);
    }
  }
  // Beacons at different depths (moored at several heights, or on a slope):
  // the layout is then 3-D and a solve without depth has a unique answer.
  // Drawn last, so the horizontal layout of a seed does not depend on it.
  const double spread = g[kBeaconDepthSpreadM];
  if (spread > 0)
    for (Vec3& p : pos) p.z() = std::max(0.5, bz + spread * (unit(s) - 0.5));
  for (int i = 0; i < n; ++i) c.config.beacons.push_back({"B" + std::to_string(i + 1), pos[i]});

  Vec3 lo = pos[0], hi = pos[0], centroid = Vec3::Zero();
  for (const Vec3& p : pos) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    centroid += p / n;
  }
  const double u = g[kVehicleU], v = g[kVehicleV];
  const double vz = g[kVehicleDepthM];
  Vec3 t;
  switch (static_cast<int>(g[kVehicleKind])) {
    case 0:  // inside the layout's bounding box
      t = Vec3(lo.x() + u * (hi.x() - lo.x()), lo.y() + v * (hi.y() - lo.y()), vz);
      break;
    case 1:  // outside: east of the box by up to one side
      t = Vec3(hi.x() + (0.1 + u) * side, lo.y() + v * (hi.y() - lo.y()), vz);
      break;
    case 2: {  // 0.5 to 3 m from beacon 1 horizontally (never on it: a zero range)
      const double r = 0.5 + 2.5 * u, a = 2.0 * std::numbers::pi * v;
      t = Vec3(pos[0].x() + r * std::cos(a), pos[0].y() + r * std::sin(a), vz);
      break;
    }
    case 3:  // on the baseline from beacon 1 to beacon 2
      t = pos[0] + u * (pos[1] - pos[0]);
      t.z() = vz;
      break;
    default:
      t = Vec3(centroid.x(), centroid.y(), vz);
  }
  c.truth_end_m = t;
  c.box_lo_m = lo;
  c.box_hi_m = hi;
  c.scale_m = std::max((hi - lo).head<2>().norm(), 1.0);
  c.config.sound_speed_mps = g[kSoundSpeedMps];
  c.config.turnaround_s = g[kTurnaroundS];
  // Transponders of different makes or settings: each its own delay, drawn
  // from a stream of its own so that the layout of a seed does not depend on it.
  if (const double spread_s = g[kTurnaroundSpreadS]; spread_s > 0.0) {
    uint64_t delays = static_cast<uint64_t>(g[kLayoutSeed]) * 0x9E3779B97F4A7C15ull + 101;
    for (Beacon& b : c.config.beacons) b.turnaround_s = g[kTurnaroundS] + spread_s * unit(delays);
  }
  double deepest_beacon_m = bz;
  for (const Vec3& p : pos) deepest_beacon_m = std::max(deepest_beacon_m, p.z());
  c.water_depth_m = std::max({20.0, deepest_beacon_m + 5.0, vz + 5.0});
  c.t0_s = ping_time_s(g);
  const double speed_mps = g[kVehicleSpeedMps], h = g[kHeadingRad];
  c.velocity_end_mps = Vec3(speed_mps * std::cos(h), speed_mps * std::sin(h), 0.0);
  c.beacon_clocks.assign(c.config.beacons.size(), ClockError{});
  if (g[kOneWay] != 0.0) {
    c.config.one_way = true;
    const double synchronised_at_s = c.t0_s - g[kSinceSyncS];
    c.vehicle_clock = {g[kVehicleClockOffsetS], g[kVehicleClockDriftPpm], synchronised_at_s};
    uint64_t clocks = static_cast<uint64_t>(g[kLayoutSeed]) * 0xD1B54A32D192ED03ull + 7;
    for (ClockError& b : c.beacon_clocks) {
      const double u = 2.0 * unit(clocks) - 1.0, w = 2.0 * unit(clocks) - 1.0;
      b = {g[kBeaconClockOffsetS] * u, g[kBeaconClockDriftPpm] * w, synchronised_at_s};
    }
  }
  return c;
}

bool Case::inexact() const {
  if (!velocity_end_mps.isZero(0.0)) return true;
  if (!config.one_way) return false;
  return !vehicle_clock.perfect() ||
         std::any_of(beacon_clocks.begin(), beacon_clocks.end(),
                     [](const ClockError& clock) { return !clock.perfect(); });
}

double ping_time_s(const Genome& g) {
  const double e = g[kPingTimeLog10S];
  return e > 0.0 ? std::pow(10.0, e) : 0.0;
}

std::vector<double> exact_twtt_s(const LblConfig& config, const Vec3& truth_end_m) {
  return straight_line_twtt_s(config, truth_end_m);
}

Ping exact_ping(const Case& c) {
  Ping p;
  p.t_s = c.t0_s;
  p.twtt_s = exact_twtt_s(c.config, c.truth_end_m);
  p.depth_m = c.truth_end_m.z();
  return p;
}

Ping moving_exact_ping(const Case& c) {
  Ping p = exact_ping(c);
  const VehicleMotion motion = motion_along(c.velocity_end_mps);
  for (size_t b = 0; b < c.config.beacons.size(); ++b) {
    const double turnaround_s = turnaround_of(c.config, b);
    p.twtt_s[b] = straight_line_legs(c.config.beacons[b].pos_end_m, c.truth_end_m, motion,
                                     c.config.sound_speed_mps, turnaround_s)
                      .twtt_s(turnaround_s);
  }
  return p;
}

Ping one_way_ping(const Case& c) {
  Ping p = exact_ping(c);
  const VehicleMotion motion = motion_along(c.velocity_end_mps);
  for (size_t b = 0; b < c.config.beacons.size(); ++b) {
    const double delay_s = turnaround_of(c.config, b);
    const ClockError clock = b < c.beacon_clocks.size() ? c.beacon_clocks[b] : ClockError{};
    const double sent_after_s = transmit_after_s(clock, c.t0_s, delay_s);
    const Vec3 from_beacon_m =
        c.truth_end_m + motion.velocity_end_mps * sent_after_s - c.config.beacons[b].pos_end_m;
    const double travel_s = motion.moving() ? back_leg_s(from_beacon_m, motion.velocity_end_mps,
                                                         c.config.sound_speed_mps)
                                            : from_beacon_m.norm() / c.config.sound_speed_mps;
    const double measured_s =
        measured_one_way_s(c.vehicle_clock, c.t0_s, delay_s, sent_after_s, travel_s);
    p.twtt_s[b] = round_trip_s(measured_s, delay_s);
  }
  return p;
}

Ping exact_ping(const LblConfig& config, const Vec3& pos_end_m, bool with_depth) {
  Ping ping;
  ping.twtt_s = exact_twtt_s(config, pos_end_m);
  if (with_depth) ping.depth_m = pos_end_m.z();
  return ping;
}

std::string numbered(std::string prefix, int n) {
  return prefix.append(std::to_string(n));
}

LblConfig standard_config() {
  LblConfig config;
  const double corners[4][2] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (int i = 0; i < 4; ++i)
    config.beacons.push_back(
        Beacon{numbered("B", i + 1), Vec3(corners[i][0], corners[i][1], kStandardBeaconDepthM)});
  config.sound_speed_mps = 1535.0;
  config.turnaround_s = 0.0;
  return config;
}

Vec3 near_standard_beacon(int index) {
  const Vec3 b = standard_config().beacons.at(static_cast<size_t>(index)).pos_end_m;
  const Vec3 inward((b.x() < 50 ? 0.5 : -0.5), (b.y() < 50 ? 0.5 : -0.5), 0.0);
  return b + inward;
}

std::vector<Vec3> on_standard_baseline(int a, int b) {
  const LblConfig config = standard_config();
  std::vector<Vec3> points;
  for (double t : {0.25, 0.5, 0.75})
    points.push_back((1 - t) * config.beacons.at(static_cast<size_t>(a)).pos_end_m +
                     t * config.beacons.at(static_cast<size_t>(b)).pos_end_m);
  return points;
}

}  // namespace lblcheck::conformance
