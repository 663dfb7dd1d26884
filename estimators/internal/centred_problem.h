// A range problem expressed relative to the centroid of the replying beacons.
// Why: beacon coordinates may be UTM-like (500 km east, 4000 km north);
// squaring them in the closed-form start would lose about 12 significant
// digits. Centred, every quantity is of the size of the array itself.
#pragma once

#include <array>

#include "estimators/range_measurements.h"

namespace lblcheck::estimators {

struct CentredProblem {
  Vec3 origin_end_m = Vec3::Zero();  // centroid of the replying beacons
  int count = 0;
  std::array<Vec3, LBLCHECK_MAX_BEACONS> beacon_local_m{};  // beacon - origin
  std::array<double, LBLCHECK_MAX_BEACONS> range_m{};
  bool depth_known = false;
  double z_local_m = 0.0;  // depth - origin.z, when depth_known

  Vec3 to_end(const Vec3& local_m) const { return local_m + origin_end_m; }
  Vec3 to_local(const Vec3& end_m) const { return end_m - origin_end_m; }
};

inline CentredProblem centre(const RangeSet& set) {
  CentredProblem p;
  p.count = set.count;
  for (int i = 0; i < set.count; ++i) p.origin_end_m += set.beacon_end_m[i];
  if (set.count > 0) p.origin_end_m /= set.count;
  for (int i = 0; i < set.count; ++i) {
    p.beacon_local_m[i] = set.beacon_end_m[i] - p.origin_end_m;
    p.range_m[i] = set.range_m[i];
  }
  p.depth_known = set.has_depth;
  p.z_local_m = set.depth_m - p.origin_end_m.z();
  return p;
}

}  // namespace lblcheck::estimators
