// A sloping site as a BELLHOP3D environment (scenarios/bellhop_env.h).
#pragma once

#include "scenarios/bellhop_env.h"

namespace lblcheck {

BellhopEnvironment bellhop3d_environment(const Scenario& scenario, const Beacon& source);

}  // namespace lblcheck
