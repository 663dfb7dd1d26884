// A scenario as a Bellhop environment file (.env, the Acoustics Toolbox's
// input format), one beacon as the source and the scenario's receiver grid
// as the receivers, so that users can run Bellhop on the same site and
// compare. Bellhop is range-symmetric about the source: each grid receiver
// becomes its horizontal range, and receivers.csv maps ranges back to the
// grid. The water is range-independent with a flat bottom, so no .ssp or
// .bty file is needed.
#pragma once

#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace lblcheck {

struct BellhopReceiver {
  int index = 0;  // ReceiverGrid::point(index)
  double x_m = 0.0, y_m = 0.0;
  double range_km = 0.0;  // horizontal, from the source beacon
};

struct BellhopEnvironment {
  std::string env_text;                    // the .env file
  std::vector<BellhopReceiver> receivers;  // grid order
  std::vector<double> ranges_km;           // the .env's receiver ranges: sorted, distinct
};

// Throws InputError naming the field for what Bellhop cannot take as given
// (a reflection coefficient other than -1 or +1, an unknown beacon id).
BellhopEnvironment bellhop_environment(const Scenario& scenario, const std::string& beacon_id);

}  // namespace lblcheck
