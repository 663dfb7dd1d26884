// Frames and basic geometry. lblcheck's local frame is "END": x east (m),
// y north (m), z depth below the surface (m, positive down). Names carry the
// frame and unit: `pos_end_m`, `twtt_s`.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace lblcheck {

using Vec3 = Eigen::Vector3d;  // END frame, metres unless the name says otherwise

struct Beacon {
  std::string id;
  Vec3 pos_end_m = Vec3::Zero();
  // The transponder's own turnaround delay inside a round trip (s), when it
  // has one; unset: the configuration's (scenario-wide) delay.
  std::optional<double> turnaround_s{};
  // The channel (or frequency slot) the transponder replies on, numbered
  // from 1; 0: not stated. Estimators are told it; the harness's acoustics
  // do not depend on it.
  int reply_channel = 0;
};

}  // namespace lblcheck
