#include "replies/internal/grt_reply_source.h"

#include <string>
#include <vector>

#include "acoustics/grt_model.h"
#include "core/errors.h"
#include "replies/grt_scenario_options.h"
#include "replies/internal/trigger_reply.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// Vehicles further than this from a beacon (horizontally) are refused with
// a clear error; tracing that far costs nothing (rays end at max_bounces).
constexpr double kMaxRange_m = 10000.0;

class GrtReplySource final : public ReplySource {
 public:
  GrtReplySource(const Scenario& scenario, double level) : tone_(scenario.signal), level_(level) {
    if (scenario.water.has_sloping_bottom())
      throw InputError(scenario.source, "water.bathymetry",
                       "model grt does not support water.bathymetry yet; use model image");
    const GrtOptions options =
        grt_options_from(scenario.grt, scenario.max_bounces, scenario.source + ": grt");
    for (const Beacon& b : scenario.beacons) {
      beacons_.push_back(b.pos_end_m);
      models_.push_back(
          std::make_unique<GrtModel>(scenario.water, b.pos_end_m, kMaxRange_m, options));
    }
  }

  size_t beacon_count() const override { return models_.size(); }
  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(models_.size());
    for (size_t b = 0; b < models_.size(); ++b) out[b] = reply(b, vehicle_end_m);
    return out;
  }
  BeaconReply reply(size_t b, const Vec3& vehicle_end_m) const override {
    return touches_beacon(vehicle_end_m, beacons_[b])
               ? immediate_reply()
               : reply_from_trigger(models_[b]->trigger(vehicle_end_m, tone_, level_));
  }
  std::string describe() const override { return "grt (trigger " + std::to_string(level_) + ")"; }

 private:
  ToneBurst tone_;
  double level_;
  std::vector<Vec3> beacons_;
  std::vector<std::unique_ptr<GrtModel>> models_;
};

}  // namespace

std::unique_ptr<ReplySource> make_grt_reply_source(const Scenario& scenario, double trigger_level) {
  return std::make_unique<GrtReplySource>(scenario, trigger_level);
}

}  // namespace lblcheck
