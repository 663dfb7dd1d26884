// The parts of a Bellhop .env that BELLHOP and BELLHOP3D share, as text.
#pragma once

#include <string>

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

}  // namespace lblcheck::bellhop_text
