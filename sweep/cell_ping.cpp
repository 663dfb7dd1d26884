#include "sweep/cell_ping.h"

#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/splitmix64.h"
#include "replies/moving_replies.h"

namespace lblcheck::sweep {

namespace {
double unit_open(uint64_t bits) {  // (0, 1), never 0 so log() is finite
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}
}  // namespace

double seeded_normal(uint64_t seed, uint64_t stream) {
  const uint64_t a = splitmix64_hash(seed ^ splitmix64_hash(stream));
  const uint64_t b = splitmix64_hash(a);
  return std::sqrt(-2.0 * std::log(unit_open(a))) * std::cos(2.0 * std::numbers::pi * unit_open(b));
}

namespace {

// The position's bit pattern names the noise stream: same place, same noise.
uint64_t cell_stream_of(const Vec3& vehicle_end_m) {
  return splitmix64_hash(std::bit_cast<uint64_t>(vehicle_end_m.x())) ^
         std::rotl(splitmix64_hash(std::bit_cast<uint64_t>(vehicle_end_m.y())), 17);
}

double noise_s(const PingSettings& settings, uint64_t stream) {
  return settings.noise_sigma_s > 0.0
             ? settings.noise_sigma_s * seeded_normal(settings.seed, stream)
             : 0.0;
}

void add_sensors(const PingSettings& settings, const Vec3& vehicle_end_m, CellPing& out) {
  if (settings.give_depth) out.ping.depth_m = vehicle_end_m.z();
  if (settings.prior_offset_m) out.ping.prior_pos_end_m = vehicle_end_m + *settings.prior_offset_m;
  out.ping.t_s = settings.t_s;
}

// Each beacon's reply labels and round trip, the same for a vehicle at rest
// and one moving: `round_trip_s(b)` gives the time of beacon b's reply.
template <typename Reply, typename RoundTrip>
void fill_replies(const std::vector<Reply>& replies, RoundTrip round_trip_s, CellPing& out) {
  out.ping.twtt_s.resize(replies.size());
  out.direct.resize(replies.size());
  out.labels.resize(replies.size());
  for (size_t b = 0; b < replies.size(); ++b) {
    out.direct[b] = replies[b].is_direct();
    out.labels[b] = replies[b].label();
    out.ping.twtt_s[b] =
        replies[b].replied ? round_trip_s(b) : std::numeric_limits<double>::quiet_NaN();
  }
}

// The ping of replies given as legs (a moving vehicle's round trips, or
// one-way times as legs at rest): each leg carries the cell's noise.
CellPing ping_of_legs(const std::vector<MovingReply>& replies, const PingSettings& settings,
                      const Vec3& vehicle_end_m) {
  CellPing out;
  out.truth_end_m = vehicle_end_m;
  const uint64_t cell_stream = cell_stream_of(vehicle_end_m);
  fill_replies(
      replies,
      [&](size_t b) {
        return replies[b].legs.twtt_s(settings.turnaround_for(b),
                                      noise_s(settings, cell_stream + b));
      },
      out);
  add_sensors(settings, vehicle_end_m, out);
  return out;
}

CellPing make_moving_cell_ping(const ReplySource& source, const PingSettings& settings,
                               const Vec3& vehicle_end_m) {
  CellPing out =
      ping_of_legs(moving_replies(source, vehicle_end_m, *settings.motion, settings.turnaround_s),
                   settings, vehicle_end_m);
  out.ping.motion = settings.motion;
  return out;
}

CellPing make_one_way_cell_ping(const ReplySource& source, const PingSettings& settings,
                                const Vec3& vehicle_end_m) {
  return ping_of_legs(
      one_way_replies(source, vehicle_end_m, settings.motion.value_or(VehicleMotion{}),
                      settings.t_s, settings.turnaround_s, *settings.one_way),
      settings, vehicle_end_m);
}

}  // namespace

CellPing make_cell_ping(const ReplySource& source, const PingSettings& settings,
                        const Vec3& vehicle_end_m) {
  if (settings.one_way) return make_one_way_cell_ping(source, settings, vehicle_end_m);
  if (settings.motion && !settings.motion->is_static()) {
    return make_moving_cell_ping(source, settings, vehicle_end_m);
  }
  CellPing out;
  out.truth_end_m = vehicle_end_m;
  const std::vector<BeaconReply> replies = source.replies(vehicle_end_m);
  const uint64_t cell_stream = cell_stream_of(vehicle_end_m);
  fill_replies(
      replies,
      [&](size_t b) {
        return round_trip_s(replies[b].one_way_s + noise_s(settings, cell_stream + b),
                            settings.turnaround_for(b));
      },
      out);
  add_sensors(settings, vehicle_end_m, out);
  return out;
}

}  // namespace lblcheck::sweep
