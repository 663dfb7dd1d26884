// A mission flown into an output folder: opens the estimator, streams
// DIR/pings.csv while flying, then writes DIR/summary.json and
// DIR/trajectory.png. Shared by `lblcheck mission` and `lblcheck demo`.
#pragma once
#include <filesystem>
#include <string>

#include "scenarios/scenario.h"
#include "sim/mission_runner.h"
#include "transport/estimator_client.h"

namespace lblcheck::sim {

// Throws InputError / SetupError for bad input or an estimator that cannot be
// opened; estimator failures during the flight are statuses in the result.
MissionResult fly_mission_to_dir(const Scenario& scenario, const MissionOptions& options,
                                 const std::string& estimator_spec,
                                 const EstimatorOptions& estimator_options,
                                 const std::filesystem::path& dir,
                                 const MissionControl& control = {});

// The same with a client already open and configured (hil-serve's accepted
// vehicle); `estimator_label` names it in the outputs. With options.helm ==
// Helm::kVehicle (and no control.autopilot) the client is handed the plan and
// steers; SetupError, before anything is written, when it cannot.
MissionResult fly_mission_with_client(const Scenario& scenario, const MissionOptions& options,
                                      EstimatorClient& client, const std::string& estimator_label,
                                      const std::filesystem::path& dir,
                                      const MissionControl& control = {});

}  // namespace lblcheck::sim
