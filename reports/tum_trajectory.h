// Trajectories in the TUM format that evo (evo_ape, evo_traj) and most SLAM
// tools read: one pose per line, "timestamp tx ty tz qx qy qz qw", space
// separated, no header. lblcheck writes the local frame's metres (x east,
// y north, z down) and the identity orientation: LBL fixes are positions.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lblcheck::reports {

struct TimedPosition {
  double t_s = 0.0;
  Vec3 pos_m = Vec3::Zero();
};

std::string tum_text(const std::vector<TimedPosition>& poses);
// Writes tum_text(poses) to `path` atomically; non-finite positions are left out.
void write_tum(const std::filesystem::path& path, const std::vector<TimedPosition>& poses);

}  // namespace lblcheck::reports
