#include "transport/latency_window.h"

#include <algorithm>
#include <cmath>

namespace lblcheck {

void LatencyWindow::add(double latency_s) {
  if (!std::isfinite(latency_s) || latency_s < 0.0) return;
  std::lock_guard lock(mutex_);
  latencies_s_[count_ % kCapacity] = latency_s;
  ++count_;
  p99_cache_s_.reset();
}

size_t LatencyWindow::observed() const {
  std::lock_guard lock(mutex_);
  return observed_locked();
}

std::optional<double> LatencyWindow::p99_s() const {
  std::lock_guard lock(mutex_);
  return p99_locked();
}

std::optional<double> LatencyWindow::p99_locked() const {
  const size_t n = observed_locked();
  if (n == 0) return std::nullopt;
  if (!p99_cache_s_) {
    std::array<double, kCapacity> sorted = latencies_s_;
    // Nearest rank: the smallest latency at or above 99 % of the window.
    const size_t rank = static_cast<size_t>(std::ceil(0.99 * static_cast<double>(n)));
    const auto at = sorted.begin() + static_cast<std::ptrdiff_t>(rank - 1);
    std::nth_element(sorted.begin(), at, sorted.begin() + static_cast<std::ptrdiff_t>(n));
    p99_cache_s_ = *at;
  }
  return p99_cache_s_;
}

double LatencyWindow::deadline_s(double cap_s) const {
  std::lock_guard lock(mutex_);
  if (observed_locked() < kMinObserved) return cap_s;
  return std::clamp(kP99Multiple * *p99_locked(), std::min(kFloor_s, cap_s), cap_s);
}

}  // namespace lblcheck
