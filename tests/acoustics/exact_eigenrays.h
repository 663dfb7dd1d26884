// An exact eigen-ray solver for a piecewise-linear sound-speed profile that
// shares no code with the ray tracer of acoustics/: rays are propagated layer
// by layer through exact circular arcs (straight lines where the gradient is
// 0), every crossing of a receiver depth is recorded with its branch (surface
// and bottom reflections, turning points, direction), and eigen-rays are the
// roots in launch angle of range(theta0) = r on one branch (a scan, then
// bisection). Amplitude from the ray tube, with the derivative of range with
// launch angle at the receiver's depth:
//   A = B sqrt(c_r cos(theta0) / (c_s r |dr/dtheta0|_z |sin(theta_r)|)),
// which is B / R in isovelocity water.
#pragma once

#include <vector>

namespace lblcheck::test {

struct ExactWater {
  double depth_m = 20.0;
  std::vector<double> z_m, c_mps;  // samples, linear between, covering [0, depth]
  double surface_reflection = -1.0, bottom_reflection = 1.0;
};

struct ExactEigenRay {
  double time_s = 0.0;
  double amplitude = 0.0;  // with the reflection coefficients
  double launch_rad = 0.0;
  int surface_bounces = 0, bottom_bounces = 0, turns = 0;
};

// Eigen-rays from a source at depth source_z_m to receivers at depth
// receiver_z_m and each of ranges_m (> 0), with at most max_bounces
// reflections; result[i] for ranges_m[i], sorted by time.
std::vector<std::vector<ExactEigenRay>> exact_eigen_rays(const ExactWater& water, double source_z_m,
                                                         double receiver_z_m,
                                                         const std::vector<double>& ranges_m,
                                                         int max_bounces);

}  // namespace lblcheck::test
