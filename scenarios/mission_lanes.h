// How many lanes a lawnmower mission sweeps, shared by the scenario check
// and the simulator so that a file `scenario check` accepts always flies.
#pragma once

#include <cmath>

#include "scenarios/scenario.h"

namespace lblcheck {

// The most lanes a mission may sweep: beyond it the waypoint list alone
// would take gigabytes.
inline constexpr double kMaxMissionLanes = 100000;

// How many lanes the area holds at lane_spacing_m, as a double so that an
// absurd ratio (a tiny spacing over a huge area) is a large number, not an
// integer overflow. A small tolerance so that 10..90 by 10 includes x = 90.
inline double mission_lane_count(const MissionSpec& m) {
  return std::floor((m.x1_m - m.x0_m) / m.lane_spacing_m + 1e-9) + 1.0;
}

}  // namespace lblcheck
