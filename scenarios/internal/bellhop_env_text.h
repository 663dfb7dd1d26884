// What BELLHOP's and BELLHOP3D's environments share: the grid receivers
// seen from the source, and the .env's common lines as text.
#pragma once

#include <string>
#include <vector>

#include "scenarios/bellhop_env.h"
#include "scenarios/scenario.h"

namespace lblcheck::bellhop_text {

// Title, frequency, medium count and the top option line.
std::string header(const Scenario& s, const Beacon& source, const char* model);
// "NMesh sigma depth" and the profile, C-linear, cut (or held) at depth_m.
std::string sound_speed(const SoundSpeedProfile& ssp, double depth_m);
// Bellhop's letter for the bottom's reflection coefficient.
char bottom_option(const Scenario& s);
// "-89 89 /"-style launch elevations; Bellhop chooses their number.
std::string elevation_fan();
// A counted list: "N ! N<name>" then the values and "/ ! <name> (<unit>)".
std::string counted_list(const std::vector<double>& values, const char* name, const char* unit);

// Every receiver of the scenario's grid, in grid order, with its horizontal
// range and bearing (degrees counter-clockwise from +x; 0 on the source)
// from the source beacon.
std::vector<BellhopReceiver> grid_receivers(const Scenario& s, const Beacon& source);

}  // namespace lblcheck::bellhop_text
