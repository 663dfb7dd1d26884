// A minimal parallel for: item i runs on thread i % threads, each writing
// only its own slot of the caller's output, so results are identical for any
// thread count. The first exception (lowest item index) is rethrown.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace lblcheck {

// threads <= 0: one per hardware thread.
inline int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

template <class Fn>
void parallel_for(size_t count, int threads, Fn&& fn) {
  const size_t n_threads = std::min(count, static_cast<size_t>(resolve_threads(threads)));
  if (n_threads <= 1) {
    for (size_t i = 0; i < count; ++i) fn(i);
    return;
  }
  std::vector<std::exception_ptr> errors(n_threads);
  std::vector<size_t> error_item(n_threads, count);
  std::vector<std::thread> pool;
  pool.reserve(n_threads);
  for (size_t t = 0; t < n_threads; ++t) {
    pool.emplace_back([&, t] {
      for (size_t i = t; i < count; i += n_threads) {
        try {
          fn(i);
        } catch (...) {
          errors[t] = std::current_exception();
          error_item[t] = i;
          return;
        }
      }
    });
  }
  for (auto& th : pool) th.join();
  size_t worst = n_threads;
  for (size_t t = 0; t < n_threads; ++t)
    if (errors[t] && (worst == n_threads || error_item[t] < error_item[worst])) worst = t;
  if (worst != n_threads) std::rethrow_exception(errors[worst]);
}

}  // namespace lblcheck
