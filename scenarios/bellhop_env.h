// A scenario as a Bellhop environment (.env, the Acoustics Toolbox's input
// format), one beacon as the source and the scenario's receiver grid as the
// receivers, so that users can run Bellhop on the same site and compare.
//
// A flat bottom is range-symmetric about the source: BELLHOP (2-D) takes
// each grid receiver as its horizontal range, and no .ssp or .bty is needed.
// A sloping bottom is not, and reflects rays out of their vertical plane, so
// it is written for BELLHOP3D: the plane as a .bty over the beam box, and the
// receivers on a polar grid (ranges x bearings) fine enough that every grid
// receiver has a polar one within the grid's spacing; receivers.csv says
// which.
#pragma once

#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace lblcheck {

struct BellhopReceiver {
  int index = 0;  // ReceiverGrid::point(index)
  double x_m = 0.0, y_m = 0.0;
  double range_km = 0.0;  // horizontal, from the source beacon
  // BELLHOP3D only: the bearing from the source (degrees counter-clockwise
  // from +x, Bellhop's theta), and the polar receiver standing in for this
  // one (indexes into ranges_km and bearings_deg) with its distance from it.
  double bearing_deg = 0.0;
  int polar_range_index = -1, polar_bearing_index = -1;
  double offset_m = 0.0;
};

struct BellhopEnvironment {
  bool three_d = false;                    // BELLHOP3D (sloping bottom) or BELLHOP
  std::string env_text;                    // the .env file
  std::string bty_text;                    // the .bty file; empty when none is needed
  std::vector<BellhopReceiver> receivers;  // grid order
  std::vector<double> ranges_km;           // the .env's receiver ranges: sorted, distinct
  std::vector<double> bearings_deg;        // BELLHOP3D's receiver bearings: increasing
};

// Throws InputError naming the field for what Bellhop cannot take as given
// (a reflection coefficient other than -1 or +1, an unknown beacon id, a
// sloping bottom that reaches the surface inside the beam box).
BellhopEnvironment bellhop_environment(const Scenario& scenario, const std::string& beacon_id);

}  // namespace lblcheck
