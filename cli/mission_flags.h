// The options `mission` and `hil-serve` share: how the mission is flown
// (--times, --trigger, --loop, --helm, --realtime, --seed, --no-depth,
// --max-duration-s, --step-s), registered once so that both commands spell
// and explain them alike.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "sim/mission_runner.h"

namespace lblcheck::cli {

struct MissionFlags {
  std::string loop = "open";
  std::string helm;                          // set by add_mission_options to the command's default
  const CLI::Option* helm_option = nullptr;  // to tell a --helm given from the default
  bool no_depth = false;
  std::string export_format;  // "" | "tum": trajectories for evo (DIR/truth.tum, DIR/estimate.tum)
  sim::MissionOptions mission;
};

// `helm_default` is "simulator" for `mission` and "vehicle" for `hil-serve`;
// `depth_to` names who gets the depth ("estimator", "vehicle software").
void add_mission_options(CLI::App& command, MissionFlags& flags, const std::string& helm_default,
                         const std::string& depth_to);

// The mission options from the flags: loop, helm and depth resolved, then
// validated (InputError naming the field). The vehicle steers only in closed
// loop: a default helm of vehicle falls back to the simulator in open loop,
// a --helm vehicle given in open loop is an error.
sim::MissionOptions resolve_mission_options(const MissionFlags& flags);

// Writes what --export asked for into `dir` after the flight.
void export_mission(const MissionFlags& flags, const sim::MissionResult& result,
                    const std::filesystem::path& dir);

}  // namespace lblcheck::cli
