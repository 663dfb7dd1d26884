// Closed-loop HIL with the vehicle software at the helm: the mission plan
// goes to it once (PLAN), then every model step its sensor readings (NAV),
// and its heading and speed set-points (HELM) drive the vehicle model. The
// LBL pings and fixes travel on the same connection (docs/protocol.md).
#pragma once
#include <memory>
#include <vector>

#include "scenarios/scenario.h"
#include "sim/autopilot.h"
#include "transport/vehicle_helm.h"

namespace lblcheck::sim {

// Sends the plan now; throws SetupError when the vehicle software refuses it
// (a plain estimator answers "ERROR unsupported"). `vehicle` must outlive the
// autopilot, as must `client`, whose description says who steers.
std::unique_ptr<Autopilot> make_wire_autopilot(wire::VehicleHelm& vehicle,
                                               const EstimatorClient& client,
                                               const std::vector<Vec3>& waypoints_end_m,
                                               double speed_mps);

// The same for any estimator client with the scenario's lawnmower plan:
// SetupError, saying what to do instead, when `client` cannot steer
// (EstimatorClient::steering: builtin:NAME, an in-process plugin) or refuses
// the plan.
std::unique_ptr<Autopilot> make_vehicle_autopilot(EstimatorClient& client, const MissionSpec& spec);

}  // namespace lblcheck::sim
