#include "sim/autopilot.h"

#include "core/errors.h"
#include "sim/internal/lawnmower.h"

namespace lblcheck::sim {
namespace {

class PlanAutopilot final : public Autopilot {
 public:
  PlanAutopilot(std::vector<Vec3> waypoints_end_m, double speed_mps, double lookahead_m,
                LoopMode loop)
      : guide_(std::move(waypoints_end_m), lookahead_m), speed_mps_(speed_mps), loop_(loop) {}

  std::string describe() const override {
    return loop_ == LoopMode::kClosed ? "simulator guidance from the navigation estimate"
                                      : "simulator guidance from the true position";
  }

  SteerOutcome steer(const SteerInputs& inputs) override {
    const Vec3& from = loop_ == LoopMode::kClosed ? inputs.nav_pos_end_m : inputs.true_pos_end_m;
    SteerOutcome out;
    out.command.heading_deg = guide_.heading_setpoint_deg(from);
    out.command.speed_mps = speed_mps_;
    out.command.done = guide_.finished();
    return out;
  }

 private:
  WaypointGuide guide_;
  double speed_mps_;
  LoopMode loop_;
};

}  // namespace

std::unique_ptr<Autopilot> make_plan_autopilot(std::vector<Vec3> waypoints_end_m, double speed_mps,
                                               double lookahead_m, LoopMode loop) {
  return std::make_unique<PlanAutopilot>(std::move(waypoints_end_m), speed_mps, lookahead_m, loop);
}

Helm parse_helm(const std::string& text) {
  if (text == "simulator") {
    return Helm::kSimulator;
  }
  if (text == "vehicle") {
    return Helm::kVehicle;
  }
  throw InputError::option("helm", "expected simulator or vehicle, got '" + text + "'");
}

}  // namespace lblcheck::sim
