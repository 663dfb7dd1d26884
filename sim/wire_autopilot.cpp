#include "sim/wire_autopilot.h"

#include "core/errors.h"
#include "sim/lawnmower.h"

namespace lblcheck::sim {
namespace {

class WireAutopilot final : public Autopilot {
 public:
  explicit WireAutopilot(wire::WireClient& vehicle) : vehicle_(vehicle) {}

  std::string describe() const override { return "vehicle software (" + vehicle_.describe() + ")"; }

  SteerOutcome steer(const SteerInputs& inputs) override {
    wire::NavRequest nav;
    nav.t_s = inputs.sensors.t_s;
    nav.depth_m = inputs.sensors.depth_m;
    nav.heading_deg = inputs.sensors.heading_deg;
    nav.speed_mps = inputs.sensors.speed_mps;
    const wire::HelmAnswer answer = vehicle_.helm(nav);
    SteerOutcome out;
    out.kind = answer.kind;
    out.reason = answer.reason;
    out.command.heading_deg = answer.setpoint.heading_deg;
    out.command.speed_mps = answer.setpoint.speed_mps;
    out.command.done = answer.setpoint.done;
    return out;
  }

 private:
  wire::WireClient& vehicle_;
};

}  // namespace

std::unique_ptr<Autopilot> make_wire_autopilot(wire::WireClient& vehicle,
                                               const std::vector<Vec3>& waypoints_end_m,
                                               double speed_mps) {
  wire::PlanHeader header;
  header.speed_mps = speed_mps;
  vehicle.send_plan(header, waypoints_end_m);
  return std::make_unique<WireAutopilot>(vehicle);
}

std::unique_ptr<Autopilot> make_vehicle_autopilot(EstimatorClient& client,
                                                  const MissionSpec& spec) {
  const char* instead =
      "; or use --helm simulator to have the simulator steer from the estimator's fixes";
  auto* vehicle = dynamic_cast<wire::WireClient*>(&client);
  if (vehicle == nullptr) {
    throw SetupError(client.describe() +
                     " cannot steer: only vehicle software speaking the wire protocol "
                     "(exec:COMMAND, tcp://HOST:PORT, a vehicle connected to hil-serve) takes "
                     "the plan and answers set-points" +
                     instead);
  }
  try {
    return make_wire_autopilot(*vehicle, lawnmower_waypoints(spec), spec.speed_mps);
  } catch (const SetupError& e) {
    throw SetupError(std::string(e.what()) + instead);
  }
}

}  // namespace lblcheck::sim
