// Who steers the simulated vehicle. Every model step the mission runner
// hands the autopilot what the vehicle's own sensors read (heading and speed
// through the water, depth: a water current is invisible to them) and the
// ping's fix when one was taken at that step, and gets heading and speed
// set-points back. Two kinds: the simulator's own guidance along the plan
// (make_plan_autopilot), and the vehicle software itself over the wire in
// closed-loop HIL (sim/wire_autopilot.h).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "transport/estimator_client.h"

namespace lblcheck::sim {

enum class LoopMode { kOpen, kClosed };

// Who steers in closed loop: the simulator's guidance from the navigation
// estimate, or the vehicle software over the wire (sim/wire_autopilot.h).
enum class Helm { kSimulator, kVehicle };

Helm parse_helm(const std::string& text);  // "simulator" | "vehicle"; InputError otherwise

// What the vehicle knows about itself at t_s.
struct NavSensors {
  double t_s = 0.0;
  std::optional<double> depth_m;  // absent when the depth sensor is not given
  double heading_deg = 0.0;       // compass, [0, 360): 0 = north (+y), 90 = east (+x)
  double speed_mps = 0.0;         // through the water
};

struct SteerInputs {
  NavSensors sensors;
  const FixOutcome* fix = nullptr;  // the fix of a ping taken at this step, else null
  // The simulator's navigation estimate: the last valid fix, carried forward
  // by dead reckoning from the sensors. Drifts with the current.
  Vec3 nav_pos_end_m = Vec3::Zero();
  Vec3 true_pos_end_m = Vec3::Zero();  // ground truth: open-loop guidance only
};

struct HelmCommand {
  double heading_deg = 0.0;  // compass set-point
  double speed_mps = 0.0;    // speed set-point (the vehicle model clamps it)
  bool done = false;         // the autopilot considers the plan flown
};

struct SteerOutcome {
  FixKind kind = FixKind::kOk;  // kOk: `command` is new; kError / kTimeout / kCrash: no command
  HelmCommand command;
  std::string reason;  // why there is no command
};

class Autopilot {
 public:
  virtual ~Autopilot() = default;
  // For outputs: "simulator (open loop)", "vehicle software (tcp-accept://...)".
  virtual std::string describe() const = 0;
  virtual SteerOutcome steer(const SteerInputs& inputs) = 0;
};

// The simulator's own line-of-sight guidance along `waypoints_end_m` at
// `speed_mps`: from the true position in open loop (the vehicle follows the
// plan), from the navigation estimate in closed loop (navigation errors bend
// the path). Done when the last leg is passed.
std::unique_ptr<Autopilot> make_plan_autopilot(std::vector<Vec3> waypoints_end_m, double speed_mps,
                                               double lookahead_m, LoopMode loop);

}  // namespace lblcheck::sim
