#include "sim/internal/wire_autopilot.h"

#include "core/errors.h"
#include "sim/internal/lawnmower.h"

namespace lblcheck::sim {
namespace {

class WireAutopilot final : public Autopilot {
 public:
  WireAutopilot(wire::VehicleHelm& vehicle, const EstimatorClient& client)
      : vehicle_(vehicle), client_(client) {}

  std::string describe() const override { return "vehicle software (" + client_.describe() + ")"; }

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
  wire::VehicleHelm& vehicle_;
  const EstimatorClient& client_;
};

}  // namespace

std::unique_ptr<Autopilot> make_wire_autopilot(wire::VehicleHelm& vehicle,
                                               const EstimatorClient& client,
                                               const std::vector<Vec3>& waypoints_end_m,
                                               double speed_mps) {
  wire::PlanHeader header;
  header.speed_mps = speed_mps;
  vehicle.send_plan(header, waypoints_end_m);
  return std::make_unique<WireAutopilot>(vehicle, client);
}

std::unique_ptr<Autopilot> make_vehicle_autopilot(EstimatorClient& client,
                                                  const MissionSpec& spec) {
  const char* instead =
      "; or use --helm simulator to have the simulator steer from the estimator's fixes";
  wire::VehicleHelm* vehicle = client.steering();
  if (vehicle == nullptr) {
    throw SetupError(client.describe() +
                     " cannot steer: only vehicle software speaking the wire protocol "
                     "(exec:COMMAND, tcp://HOST:PORT, a vehicle connected to hil-serve) takes "
                     "the plan and answers set-points" +
                     instead);
  }
  try {
    return make_wire_autopilot(*vehicle, client, lawnmower_waypoints(spec), spec.speed_mps);
  } catch (const SetupError& e) {
    throw SetupError(std::string(e.what()) + instead);
  }
}

}  // namespace lblcheck::sim
