// Closed-loop HIL from the harness's side: vehicle software that steers
// takes the mission plan once (PLAN and its WAYPOINTs), then answers each
// sensor reading (NAV) with heading and speed set-points (HELM); see
// docs/protocol.md, "Closed-loop HIL". An EstimatorClient that can steer
// hands out this interface from steering().
#pragma once

#include <string>
#include <vector>

#include "core/geometry.h"
#include "transport/estimator_client.h"
#include "transport/wire_messages.h"

namespace lblcheck::wire {

// The vehicle software's answer to NAV in closed-loop HIL.
struct HelmAnswer {
  FixKind kind = FixKind::kError;  // kOk with a set-point; else kError, kTimeout or kCrash
  HelmReply setpoint;
  std::string reason;  // why there is no set-point
};

class VehicleHelm {
 public:
  virtual ~VehicleHelm() = default;
  // Gives the peer the mission plan and waits for READY; the plan is sent
  // again after a reconnect. Throws SetupError naming the peer when it
  // refuses, e.g. a plain estimator answering "ERROR unsupported".
  virtual void send_plan(const PlanHeader& header, const std::vector<Vec3>& waypoints_end_m) = 0;
  // Sends the vehicle's sensor readings (NAV; the id is assigned here) and
  // waits one fix deadline for its set-points (HELM). Failures are statuses.
  virtual HelmAnswer helm(const NavRequest& sensors) = 0;
};

}  // namespace lblcheck::wire
