// Frames and basic geometry. lblcheck's local frame is "END": x east (m),
// y north (m), z depth below the surface (m, positive down). Names carry the
// frame and unit: `pos_end_m`, `twtt_s`.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lblcheck {

using Vec3 = Eigen::Vector3d;  // END frame, metres unless the name says otherwise

struct Beacon {
  std::string id;
  Vec3 pos_end_m = Vec3::Zero();
};

}  // namespace lblcheck
