// A brute-force least-squares reference for the multilateration oracle: a
// dense grid over a region that provably holds every global minimiser, then
// a plain Levenberg-Marquardt polish of the grid's best local minima. It
// shares no code with the oracle (own ranges, own cost, own solver), so the
// oracle's global search can be checked against it.
#pragma once

#include <vector>

#include "core/ping.h"

namespace lblcheck::dense_ls {

struct DenseMinimum {
  Vec3 pos_end_m = Vec3::Zero();
  double cost_m2 = 0.0;
  int seeds_polished = 0;
};

// The least-squares cost sum (|p - b| - range)^2 over the replying beacons,
// at (x, y, depth) when the ping has a depth; computed about the replying
// beacons' centroid.
double cost_m2(const LblConfig& config, const Ping& ping, const Vec3& pos_end_m);

// The lowest cost found. bound_pos_end_m is any position (e.g. the truth):
// every minimiser costs at most as much as it, so lies within
// range + sqrt(its cost) of every beacon; that box is gridded with
// cells_per_axis cells (2-D at known depth, 3-D otherwise).
DenseMinimum dense_minimum(const LblConfig& config, const Ping& ping, const Vec3& bound_pos_end_m,
                           int cells_per_axis);

}  // namespace lblcheck::dense_ls
