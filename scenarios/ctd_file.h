// A CTD cast from a CSV file (header row depth_m,temperature_c,salinity_psu,
// other columns ignored, '#' lines skipped), read with the fast C++ CSV
// parser. Errors name the file, line and column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/seawater_sound_speed.h"

namespace lblcheck {

// Checks each sample as a scenario's inline cast is checked (depths strictly
// increasing, within the equation's range).
std::vector<CtdSample> read_ctd_file(const std::filesystem::path& path,
                                     SoundSpeedEquation equation);

}  // namespace lblcheck
