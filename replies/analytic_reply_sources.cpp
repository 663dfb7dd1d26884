#include "replies/internal/analytic_reply_sources.h"

#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "replies/internal/trigger_reply.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// Straight-line distance over the nominal sound speed: what a perfect
// transponder in isovelocity water would time.
class ExactReplySource final : public ReplySource {
 public:
  explicit ExactReplySource(const Scenario& scenario) {
    for (const Beacon& b : scenario.beacons) water_.beacons_end_m.push_back(b.pos_end_m);
    water_.sound_speed_mps = nominal_sound_speed_mps(scenario.water);
  }

  size_t beacon_count() const override { return water_.beacons_end_m.size(); }
  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(water_.beacons_end_m.size());
    for (size_t b = 0; b < out.size(); ++b) out[b] = reply(b, vehicle_end_m);
    return out;
  }
  BeaconReply reply(size_t beacon, const Vec3& vehicle_end_m) const override {
    BeaconReply r;
    r.replied = true;
    r.one_way_s = (vehicle_end_m - water_.beacons_end_m[beacon]).norm() / water_.sound_speed_mps;
    return r;
  }
  const StraightLineWater* straight_lines() const override { return &water_; }
  std::string describe() const override { return "exact"; }

 private:
  StraightLineWater water_;
};

// The paper's physics: the beacon's tone burst over every eigen-ray, timed
// where |V| first reaches the trigger level (which may be a later arrival,
// or never).
class ImageReplySource final : public ReplySource {
 public:
  ImageReplySource(const Scenario& scenario, double trigger_level)
      : beacons_(scenario.beacons),
        water_(scenario.water),
        tone_(scenario.signal),
        max_bounces_(scenario.max_bounces),
        level_(trigger_level) {}

  size_t beacon_count() const override { return beacons_.size(); }
  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(beacons_.size());
    Arrivals arrivals;
    for (size_t b = 0; b < beacons_.size(); ++b) out[b] = reply_into(b, vehicle_end_m, arrivals);
    return out;
  }
  BeaconReply reply(size_t beacon, const Vec3& vehicle_end_m) const override {
    Arrivals arrivals;
    return reply_into(beacon, vehicle_end_m, arrivals);
  }
  std::string describe() const override { return "image (trigger " + std::to_string(level_) + ")"; }

 private:
  // `arrivals` is scratch space, reused across beacons.
  BeaconReply reply_into(size_t b, const Vec3& vehicle_end_m, Arrivals& arrivals) const {
    if (touches_beacon(vehicle_end_m, beacons_[b].pos_end_m)) return immediate_reply();
    image_arrivals_into(water_, beacons_[b].pos_end_m, vehicle_end_m, max_bounces_, arrivals);
    return reply_from_trigger(detect_trigger(arrivals, tone_, level_));
  }

  std::vector<Beacon> beacons_;
  Waveguide water_;
  ToneBurst tone_;
  int max_bounces_;
  double level_;
};

}  // namespace

std::unique_ptr<ReplySource> make_exact_reply_source(const Scenario& scenario) {
  return std::make_unique<ExactReplySource>(scenario);
}

std::unique_ptr<ReplySource> make_image_reply_source(const Scenario& scenario,
                                                     double trigger_level) {
  return std::make_unique<ImageReplySource>(scenario, trigger_level);
}

}  // namespace lblcheck
