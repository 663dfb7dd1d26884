// How long an out-of-process estimator usually takes, for the adaptive
// deadline (docs/reliability.md, "Hangs"): a rolling window of the latencies
// of its answered fixes, and the deadline they suggest, 20 x their p99,
// never under 20 ms nor over the full fix_timeout_s. The deadline only says
// when to stop waiting in line for a fix and set it aside (wire_client.h,
// LateFix); no verdict is ever judged by it.
#pragma once

#include <array>
#include <cstddef>
#include <mutex>
#include <optional>

namespace lblcheck {

// Thread-safe: a late fix's answer is added from the thread that waits for it.
class LatencyWindow {
 public:
  static constexpr size_t kCapacity = 256;    // the latest fixes kept
  static constexpr size_t kMinObserved = 20;  // fewer: the full cap is the deadline
  static constexpr double kP99Multiple = 20.0;
  static constexpr double kFloor_s = 0.020;

  // One answered fix's latency (request to answer); non-finite or negative ignored.
  void add(double latency_s);
  size_t observed() const;
  // The 99th percentile (nearest rank) of the window; nullopt when empty.
  std::optional<double> p99_s() const;
  // clamp(20 x p99, 20 ms, cap_s) once kMinObserved fixes were seen; cap_s before.
  double deadline_s(double cap_s) const;

 private:
  size_t observed_locked() const { return count_ < kCapacity ? count_ : kCapacity; }
  std::optional<double> p99_locked() const;

  mutable std::mutex mutex_;
  std::array<double, kCapacity> latencies_s_{};
  size_t count_ = 0;  // fixes added so far (the window holds the last kCapacity)
  mutable std::optional<double> p99_cache_s_;
};

}  // namespace lblcheck
