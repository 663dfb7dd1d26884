#include "acoustics/reply_source.h"

#include <cmath>
#include <filesystem>

#include "acoustics/grt_reply_source.h"
#include "acoustics/reply_table_source.h"
#include "core/errors.h"
#include "oracle/image_method.h"
#include "oracle/signal.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"

namespace lblcheck {

std::string BeaconReply::label() const {
  if (!replied) return "none";
  if (bounces == 0) return "direct";
  return "bounce:" + std::to_string(bounces);
}

namespace {

// Straight-line distance over the nominal sound speed: what a perfect
// transponder in isovelocity water would time.
class ExactReplySource final : public ReplySource {
 public:
  explicit ExactReplySource(const Scenario& scenario)
      : beacons_(scenario.beacons), speed_mps_(nominal_sound_speed_mps(scenario.water)) {}

  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(beacons_.size());
    for (size_t b = 0; b < beacons_.size(); ++b) {
      out[b].replied = true;
      out[b].one_way_s = (vehicle_end_m - beacons_[b].pos_end_m).norm() / speed_mps_;
    }
    return out;
  }
  std::string describe() const override { return "exact"; }

 private:
  std::vector<Beacon> beacons_;
  double speed_mps_;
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

  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(beacons_.size());
    Arrivals arrivals;
    for (size_t b = 0; b < beacons_.size(); ++b) {
      if ((vehicle_end_m - beacons_[b].pos_end_m).norm() < 1e-9) {
        // At the beacon itself the 1/S amplitude is unbounded: the reply is
        // immediate, as a transponder touching the beacon would hear it.
        out[b].replied = true;
        continue;
      }
      image_arrivals_into(water_, beacons_[b].pos_end_m, vehicle_end_m, max_bounces_, arrivals);
      const TriggerResult trigger = detect_trigger(arrivals, tone_, level_);
      out[b].replied = trigger.replied;
      out[b].one_way_s = trigger.replied ? trigger.time_s : 0.0;
      out[b].bounces = trigger.replied ? trigger.bounces : 0;
    }
    return out;
  }
  std::string describe() const override { return "image (trigger " + std::to_string(level_) + ")"; }

 private:
  std::vector<Beacon> beacons_;
  Waveguide water_;
  ToneBurst tone_;
  int max_bounces_;
  double level_;
};

void require_trigger_level(double level) {
  if (!std::isfinite(level) || level <= 0.0) {
    throw InputError("--trigger", "trigger level must be a finite number > 0 (volts), got " +
                                      std::to_string(level));
  }
}

}  // namespace

std::unique_ptr<ReplySource> make_reply_source(const std::string& kind_spec,
                                               const Scenario& scenario, double trigger_level) {
  if (kind_spec == "exact") return std::make_unique<ExactReplySource>(scenario);
  if (kind_spec == "image") {
    require_trigger_level(trigger_level);
    if (!scenario.water.sound_speed.is_constant()) {
      throw InputError("--times",
                       "image times need a constant sound speed (the image method is "
                       "isovelocity); use grt for a depth-dependent profile");
    }
    return std::make_unique<ImageReplySource>(scenario, trigger_level);
  }
  // Owners of the Gaussian ray tracer and the reply-time tables add their cases here.
  if (kind_spec == "grt") {
    require_trigger_level(trigger_level);
    return make_grt_reply_source(scenario, trigger_level);
  }
  if (kind_spec.rfind("table:", 0) == 0) {
    if (kind_spec.size() == 6) throw InputError("--times", "table: needs a file, table:FILE");
    return make_table_reply_source(std::filesystem::path(kind_spec.substr(6)), scenario);
  }
  throw InputError("--times", "unknown reply-time source '" + kind_spec +
                                  "' (expected exact, image, grt or table:FILE)");
}

}  // namespace lblcheck
