// The `reference` estimator's solver as a plain C++ function: closed-form
// start, Gauss-Newton on the slant ranges, an outlier check. The ABI table
// in reference_estimator.cpp is a thin wrapper around it (and the in-process
// benchmark compares the two).
//
// Choices, and why:
// - Depth known (the normal case: every AUV has a depth sensor): a 2-D solve
//   at that depth; at least 3 replies from beacons not on one line. Two
//   replies give two mirror solutions, so they give NO_FIX, never a guess.
// - Depth unknown: a 3-D solve. Four or more beacons off one plane give a
//   unique answer. Coplanar beacons (any 3, or the usual square at one
//   depth) give two roots mirrored in the beacon plane. With a prior, the
//   root nearer the prior wins. Without one: a root above the sea surface
//   (z < 0) is impossible, so the other wins; otherwise the SHALLOWER root
//   wins, because LBL transponders are normally moored near the seabed with
//   the vehicle above them. The fix then says so in its reason.
// - Outliers: with a residual RMS over outlier_rms_m and a reply to spare,
//   each reply is left out in turn; when exactly one subset is consistent it
//   is used (the reason names the rejected beacon). Two consistent subsets
//   mean the outlier cannot be told apart (3 replies at a known depth leave
//   one degree of freedom, too little to expose a bad range). Else NO_FIX
//   with the residual in the reason: never a silent large error.
#pragma once

#include <string>

#include "estimators/range_measurements.h"

namespace lblcheck::estimators {

struct ReferenceSettings {
  double outlier_rms_m = 1.0;     // residual RMS above which the ranges are inconsistent
  double range_sigma_m = 0.015;   // one-way range noise for the covariance (1e-5 s at 1500 m/s)
  int max_iterations = 30;        // Gauss-Newton
  double max_range_m = 100000.0;  // longer ranges are refused as invalid input
};

struct ReferenceSolution {
  lblcheck_status status = LBLCHECK_NO_FIX;
  Vec3 pos_end_m = Vec3::Zero();  // when status == LBLCHECK_OK
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();
  double rms_m = 0.0;         // residual RMS of the ranges used
  int rejected_beacon = -1;   // config index of an outlier left out, else -1
  uint32_t used_beacons = 0;  // bit b: config beacon b's reply was used
  // One of two mirror roots, both in the water, picked by the prior or by
  // the shallower-root convention rather than forced by the surface.
  bool ambiguous = false;
  std::string reason;  // empty for a plain fix
};

ReferenceSolution solve_reference(const RangeSet& ranges, const ReferenceSettings& settings);

}  // namespace lblcheck::estimators
