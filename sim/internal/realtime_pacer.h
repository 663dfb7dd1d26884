// Paces a simulated clock to wall-clock time, as a real HIL rig needs (the
// vehicle software runs on its own clock). Sleeps until the wall time that
// corresponds to a simulated time; never tries to catch up by skipping.
#pragma once
#include <chrono>

namespace lblcheck::sim {

class RealtimePacer {
 public:
  explicit RealtimePacer(bool enabled)
      : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  // Blocks until `sim_t_s` seconds of wall time have passed since construction
  // (returns at once when disabled or already late).
  void wait_until(double sim_t_s) const;
  // Wall seconds since construction.
  double wall_elapsed_s() const;

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lblcheck::sim
