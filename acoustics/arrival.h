// An arrival: one eigen-ray (or one GRT ray contribution) reaching a receiver.
// Both acoustic models (the image method and Gaussian ray tracing) produce
// lists of these; one signal synthesis and one trigger detection
// (acoustics/signal.h) consume them.
#pragma once

#include <vector>

namespace lblcheck {

struct Arrival {
  double time_s = 0.0;     // travel time source -> receiver
  double path_m = 0.0;     // path length S_i
  double amplitude = 0.0;  // B_i / S_i (B_i: product of reflection coefficients), without Q R;
                           // GRT contributions also carry their Gaussian weight W(q_i)
  int surface_bounces = 0;
  int bottom_bounces = 0;
  // Carrier phase (radians): the arrival sounds amplitude * s(t - time_s)
  // with the burst's carrier sin(w tau) advanced to sin(w tau + phase_rad).
  // 0 for the image method's and GRT's rays (their sign is in the
  // amplitude); a Bellhop ray through a caustic has -pi/2. Last, so that
  // brace-initialised arrivals keep their meaning.
  double phase_rad = 0.0;

  int bounces() const { return surface_bounces + bottom_bounces; }
};

using Arrivals = std::vector<Arrival>;

}  // namespace lblcheck
