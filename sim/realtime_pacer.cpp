#include "sim/internal/realtime_pacer.h"

#include <thread>

namespace lblcheck::sim {

void RealtimePacer::wait_until(double sim_t_s) const {
  if (!enabled_) return;
  const auto target = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(sim_t_s));
  std::this_thread::sleep_until(target);
}

double RealtimePacer::wall_elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace lblcheck::sim
