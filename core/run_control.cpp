#include "core/run_control.h"

#include <algorithm>
#include <thread>

namespace lblcheck {

int RunControl::thread_count() const {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace lblcheck
