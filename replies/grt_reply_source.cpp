#include "replies/internal/grt_reply_source.h"

#include <string>
#include <vector>

#include <algorithm>
#include <cmath>

#include "acoustics/grt_model.h"
#include "acoustics/slope_grt.h"
#include "replies/grt_scenario_options.h"
#include "replies/internal/trigger_reply.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// Vehicles further than this from a beacon (horizontally) are refused with
// a clear error; tracing that far costs nothing (rays end at max_bounces).
constexpr double kMaxRange_m = 10000.0;

}  // namespace

double sloping_reach_m(const Scenario& scenario, const Beacon& beacon) {
  // The receivers a sloping-bottom model serves lie in the receiver grid or
  // the mission area; a leg runs at most a few times that far.
  double reach_m = 1.0;
  const auto add = [&](double x, double y) {
    reach_m = std::max(reach_m, std::hypot(x - beacon.pos_end_m.x(), y - beacon.pos_end_m.y()));
  };
  for (double x : {scenario.grid.x0_m, scenario.grid.x1_m})
    for (double y : {scenario.grid.y0_m, scenario.grid.y1_m}) add(x, y);
  if (scenario.mission)
    for (double x : {scenario.mission->x0_m, scenario.mission->x1_m})
      for (double y : {scenario.mission->y0_m, scenario.mission->y1_m}) add(x, y);
  return 4.0 * reach_m + 100.0;
}

namespace {

class GrtReplySource final : public ReplySource {
 public:
  GrtReplySource(const Scenario& scenario, double level) : tone_(scenario.signal), level_(level) {
    const GrtOptions options =
        grt_options_from(scenario.grt, scenario.max_bounces, scenario.source + ": grt");
    for (const Beacon& b : scenario.beacons) {
      beacons_.push_back(b.pos_end_m);
      if (scenario.water.has_sloping_bottom()) {
        sloping_.push_back(std::make_unique<SlopeGrtModel>(
            scenario.water, b.pos_end_m, sloping_reach_m(scenario, b), scenario.max_bounces));
      } else {
        models_.push_back(
            std::make_unique<GrtModel>(scenario.water, b.pos_end_m, kMaxRange_m, options));
      }
    }
  }

  size_t beacon_count() const override { return beacons_.size(); }
  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(beacons_.size());
    for (size_t b = 0; b < beacons_.size(); ++b) out[b] = reply(b, vehicle_end_m);
    return out;
  }
  BeaconReply reply(size_t b, const Vec3& vehicle_end_m) const override {
    if (touches_beacon(vehicle_end_m, beacons_[b])) return immediate_reply();
    return reply_from_trigger(sloping_.empty()
                                  ? models_[b]->trigger(vehicle_end_m, tone_, level_)
                                  : sloping_[b]->trigger(vehicle_end_m, tone_, level_));
  }
  std::string describe() const override { return "grt (trigger " + std::to_string(level_) + ")"; }

 private:
  ToneBurst tone_;
  double level_;
  std::vector<Vec3> beacons_;
  std::vector<std::unique_ptr<GrtModel>> models_;        // flat bottom
  std::vector<std::unique_ptr<SlopeGrtModel>> sloping_;  // tilted bottom
};

}  // namespace

std::unique_ptr<ReplySource> make_grt_reply_source(const Scenario& scenario, double trigger_level) {
  return std::make_unique<GrtReplySource>(scenario, trigger_level);
}

}  // namespace lblcheck
